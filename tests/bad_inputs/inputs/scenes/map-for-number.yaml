extends: /work/wt23/scenes/small-dig.yaml
seed: {a: 1}
