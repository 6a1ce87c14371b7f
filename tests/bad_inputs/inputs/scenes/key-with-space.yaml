extends: {scenes}/small-dig.yaml
pile height: 1
