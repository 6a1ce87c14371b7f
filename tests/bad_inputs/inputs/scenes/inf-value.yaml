extends: {scenes}/small-dig.yaml
global_damping: .inf
