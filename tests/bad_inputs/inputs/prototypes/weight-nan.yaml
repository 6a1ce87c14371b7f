prototypes:
  - name: t
    weight: .nan
    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]
