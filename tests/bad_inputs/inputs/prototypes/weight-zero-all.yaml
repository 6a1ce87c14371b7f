prototypes:
  - name: t
    weight: 0
    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]
