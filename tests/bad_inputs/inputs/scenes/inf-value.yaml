extends: /work/wt23/scenes/small-dig.yaml
global_damping: .inf
