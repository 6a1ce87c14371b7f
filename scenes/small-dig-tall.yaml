# The small dig on a taller pile (H = 0.19 m instead of 0.15 m), the bucket on the same
# programmed path: a third series, in H, beside the small dig and the dig through the pile
# (small-dig-through.yaml), for a campaign of three series (docs/analysis.md, "A campaign of
# several series"; test hidden.campaign_physical).
extends: small-dig.yaml
pile:
  height_m: 0.19             # m, H
