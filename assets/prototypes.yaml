# Particle prototype library (the paper's Figure 7: six shapes in equal numbers).
# Each prototype lists the vertices of a convex polyhedron, in any units and any
# position: bucketdem takes the convex hull, moves it to its principal frame and
# scales it to unit volume. A particle of size d then has volume d^3 (m^3): d is
# the side of the cube of equal volume, which for the cube is its sieve size.
# Edit freely: add shapes, change vertices; `weight` sets relative numbers.
prototypes:
  - name: cube
    weight: 1
    vertices: [[-1,-1,-1], [1,-1,-1], [1,1,-1], [-1,1,-1], [-1,-1,1], [1,-1,1], [1,1,1], [-1,1,1]]
  - name: tetrahedron          # regular
    weight: 1
    vertices: [[1,1,1], [1,-1,-1], [-1,1,-1], [-1,-1,1]]
  - name: square_pyramid       # base 2 x 2, height 1.6
    weight: 1
    vertices: [[-1,-1,0], [1,-1,0], [1,1,0], [-1,1,0], [0,0,1.6]]
  - name: frustum              # 6 faces: truncated square pyramid, base 2 x 2, top 1.2 x 1.2, height 1.2
    weight: 1
    vertices: [[-1,-1,0], [1,-1,0], [1,1,0], [-1,1,0], [-0.6,-0.6,1.2], [0.6,-0.6,1.2], [0.6,0.6,1.2], [-0.6,0.6,1.2]]
  - name: parallelepiped       # 6 faces: an oblique, elongated block (edges 2.4, 1.6, 1.0; sheared)
    weight: 1
    vertices: [[0,0,0], [2.4,0,0], [0.5,1.6,0], [2.9,1.6,0], [0.3,0.2,1.0], [2.7,0.2,1.0], [0.8,1.8,1.0], [3.2,1.8,1.0]]
  - name: octahedron           # 8 faces: flattened, elongated (semi-axes 1.2, 0.9, 0.7)
    weight: 1
    vertices: [[1.2,0,0], [-1.2,0,0], [0,0.9,0], [0,-0.9,0], [0,0,0.7], [0,0,-0.7]]
