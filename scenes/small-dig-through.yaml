# The small dig with its bucket path 50 mm higher: the blade runs through the
# pile's body, where grains pass under it, instead of along the floor, where they are only
# pushed. There the paper's signature appears: the soil pushes the bucket up while it
# penetrates (vertical force -190 to -710 N between 1 and 2 s after contact, six piles), and
# finer grains push less (particle_size 0.6: -120 to -350 N, four piles), as the paper found
# for its 14 -> 9 mm grains (docs/analysis.md, "The paper's case: a path through the pile").
extends: small-dig.yaml
trajectory:
  kind: csv
  file: small-dig-through-trajectory.csv
