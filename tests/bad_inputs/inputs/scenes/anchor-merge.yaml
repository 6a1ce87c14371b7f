extends: {scenes}/small-dig.yaml
x: &x {height_m: 0.1}
pile:
  <<: *x
