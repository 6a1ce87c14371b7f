# Table I, experiment #8: pile H = 0.31 m, bucket initial elevation h = 0.16 m.
extends: ../pile-H031.yaml
trajectory:
  start:
    z_m: 0.16                # m, h
