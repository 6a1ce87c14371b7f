extends: {scenes}/small-dig.yaml
pile:
  height_m: "0.1"
