extends: cycle-a.yaml
