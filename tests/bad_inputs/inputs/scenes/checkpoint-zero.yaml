extends: {scenes}/small-dig.yaml
output:
  checkpoint_interval_s: -1
