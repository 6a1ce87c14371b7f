prototypes:
  - name: t
    vertices: [[0,0],[1,0,0],[0,1,0],[0,0,1]]
