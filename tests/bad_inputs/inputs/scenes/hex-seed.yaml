extends: {scenes}/small-dig.yaml
seed: 0x1g
