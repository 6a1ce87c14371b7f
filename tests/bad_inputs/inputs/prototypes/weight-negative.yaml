prototypes:
  - name: t
    weight: -1
    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]
