# The level bed of the blade check (docs/validation.md, section 6): the paper's grains
# (base.yaml: 10-20 mm, D50 14 mm, phi = 35 deg, beta_d = 0.02) in a plane-strain slice
# 0.10 m wide between frictionless side plates, filled into a box 0.70 m long, settled,
# struck off level at H = 0.16 m and settled again (pile.mode bed: the gate stays). The
# blade scenes beside it extend this file and share its cached bed.
extends: ../base.yaml
bin:
  width_m: 0.10              # m, the slice: five of the largest grains
  frictionless_sides: true   # no wall holds the grains back: plane strain
  wall_height_m: 0.35        # m, lower plates: shorter drops than the paper's 0.70 m
pile_box:
  length_m: 0.70             # m, the bed's length in front of the blade (gate at x = 0)
  start_x_m: 0.70            # m, the back plate's inner face
pile:
  mode: bed                  # fill, settle, strike off at H, settle; the gate stays
  height_m: 0.16             # m, the bed's surface (the deepest cut, 0.12 m, leaves 0.04 m below the blade)
  fill_margin: 1.10
  flow_min_s: 0.1            # s, the fill's settling before the strike-off
bucket:
  mesh: ../../assets/blade-slice.obj   # one vertical plate across the slice (docs/bucket.md)
dig:
  duration_s: 4.2            # s: the 4 s push and a margin
  hold_s: 0                  # s: the run ends with the trajectory
output:
  snapshot_interval_s: 2.0   # s between VTK snapshots
