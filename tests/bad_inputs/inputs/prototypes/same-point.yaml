prototypes:
  - name: t
    vertices: [[1,1,1],[1,1,1],[1,1,1],[1,1,1]]
