# Table I, experiment #4: pile H = 0.23 m, bucket initial elevation h = 0.16 m.
extends: ../pile-H023.yaml
trajectory:
  start:
    z_m: 0.16                # m, h
