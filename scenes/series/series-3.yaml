# Table I, experiment #3: pile H = 0.23 m, bucket initial elevation h = 0.12 m.
extends: ../pile-H023.yaml
trajectory:
  start:
    z_m: 0.12                # m, h
