extends: {scenes}/small-dig.yaml
pile:
  height_m: 0.1
   cut_slope_deg: 20
