# The slope study's single-shape arm (docs/validation.md, section 1): only the cube of
# the paper's six shapes (assets/prototypes.yaml), so that a pile of one shape can be
# compared with the mixed pile on the same slice.
prototypes:
  - name: cube
    weight: 1
    vertices: [[-1,-1,-1], [1,-1,-1], [1,1,-1], [-1,1,-1], [-1,-1,1], [1,-1,1], [1,1,1], [-1,1,1]]
