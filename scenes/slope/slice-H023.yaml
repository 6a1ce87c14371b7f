# The slope study's pile (docs/validation.md, section 1): the paper's H = 0.23 m pile and
# grains (10-20 mm) in a slice 0.06 m wide between frictionless side plates, a tenth of the
# paper's 0.60 m bin, so that a pile costs a tenth of the full one (about 1 600 grains). The
# frictionless plates stand for the rest of a wide pile (no wall holds grains back); the
# slope and unit weight are measured across the slice's whole width.
extends: ../pile-H023.yaml
bin:
  width_m: 0.06              # m, three of the largest grains
  frictionless_sides: true
# the paper's protocol, written out: the study asks what the dam break leaves, and its arms
# vary it
pile_box:
  length_m: 0.40             # m, the paper's box
pile:
  fill_margin: 1.10
  cut_slope_deg: 0
