extends: {scenes}/small-dig.yaml
seed: 99999999999999999999999
