extends: {scenes}/small-dig.yaml
seed: 1
seed: 2
