prototypes:
  - name: t
    colour: red
    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]
