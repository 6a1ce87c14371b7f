# Table I, experiment #1: pile H = 0.23 m, bucket initial elevation h = 0.04 m.
extends: ../pile-H023.yaml
trajectory:
  start:
    z_m: 0.04                # m, h
