extends: {scenes}/small-dig.yaml
pile:
  max_fill_batches: 2.5
