extends: {scenes}/small-dig.yaml
pile:
  height_m: 0.1
  height_m: 0.12
