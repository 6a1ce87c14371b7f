# A probe of the blade check (docs/validation.md, section 6): the flat blade through the level
# bed of bed.yaml at a cutting depth of 0.03 m (two D50), pushed 0.06 m only, for the
# depth-independent part of the force at the shallowest cut.
extends: bed.yaml
trajectory:
  kind: csv
  file: push-d003.csv
dig:
  duration_s: 1.3            # s
