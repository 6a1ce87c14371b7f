extends: {scenes}/small-dig.yaml
pile:
  height_m: 0.5
bin:
  wall_height_m: 0.2
