extends: /work/wt23/scenes/small-dig.yaml
pile height: 1
