extends: {scenes}/small-dig.yaml
pile:
  height_m: .nan
