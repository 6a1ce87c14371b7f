extends: {scenes}/small-dig.yaml
seed: {a: 1}
