# The small dig with grains twice the paper's size instead of three times (20-40 mm, about
# 3.4 times as many grains), for the hidden-effect tests of label `hidden_fine`: on the
# small dig one pile differs from the next by a few 0.2 kg grains in the bucket, which
# swamps the hidden effects; here a grain weighs a third of that. A run costs about six
# small digs (more grains, and a time step 0.54 times as long).
extends: small-dig.yaml

soil:
  size_scale: 2              # 20-40 mm
