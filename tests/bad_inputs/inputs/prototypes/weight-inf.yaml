prototypes:
  - name: t
    weight: .inf
    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]
