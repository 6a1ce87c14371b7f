# Series 1 (scenes/series/series-1.yaml) with the cutting edge bevelled: the floor plate's
# underside rises at 30 deg to a sharp edge (assets/bucket_bevelled.obj, docs/bucket.md). The
# experiment of docs/validation.md, section 3: whether the 6 mm blunt front face of the floor
# plate, where the push's load bears, is what stops the push at the rig's 200 N after 4 cm
# (it is not: 4.4 cm with the bevel, seed 1).
# The pile is series 1's (the bucket is not part of the pile's cache key).
extends: ../series/series-1.yaml
bucket:
  mesh: ../../assets/bucket_bevelled.obj
