extends: cycle-b.yaml
