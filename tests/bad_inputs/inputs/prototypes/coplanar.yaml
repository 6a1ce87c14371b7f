prototypes:
  - name: t
    vertices: [[0,0,0],[1,0,0],[0,1,0],[1,1,0],[2,3,0]]
