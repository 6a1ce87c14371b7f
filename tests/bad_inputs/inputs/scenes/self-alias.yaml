extends: {scenes}/small-dig.yaml
render:
  snapshot_times_s: &a [1, *a]
