prototypes:
  - name: t
    vertices: [[0,0,0],[1e308,0,0],[0,1e308,0],[0,0,1e308]]
