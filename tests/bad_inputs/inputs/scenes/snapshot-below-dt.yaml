extends: {scenes}/small-dig.yaml
output:
  snapshot_interval_s: 1e-9
