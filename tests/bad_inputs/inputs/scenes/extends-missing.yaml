extends: no-such-base.yaml
