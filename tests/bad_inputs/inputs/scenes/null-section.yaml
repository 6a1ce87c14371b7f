extends: /work/wt23/scenes/small-dig.yaml
contact: ~
soil: 3
