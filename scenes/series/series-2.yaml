# Table I, experiment #2: pile H = 0.23 m, bucket initial elevation h = 0.08 m.
extends: ../pile-H023.yaml
trajectory:
  start:
    z_m: 0.08                # m, h
