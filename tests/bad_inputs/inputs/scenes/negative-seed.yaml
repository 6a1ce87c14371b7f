extends: {scenes}/small-dig.yaml
seed: -1
