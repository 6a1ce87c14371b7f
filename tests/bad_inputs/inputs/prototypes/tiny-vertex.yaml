prototypes:
  - name: t
    vertices: [[0,0,0],[1e-300,0,0],[0,1e-300,0],[0,0,1e-300]]
