# Table I, experiment #6: pile H = 0.31 m, bucket initial elevation h = 0.08 m.
extends: ../pile-H031.yaml
trajectory:
  start:
    z_m: 0.08                # m, h
