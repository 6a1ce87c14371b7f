extends: {scenes}/small-dig.yaml
contact: ~
soil: 3
