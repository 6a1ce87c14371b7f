# Table I, experiment #9: pile H = 0.31 m, bucket initial elevation h = 0.23 m.
extends: ../pile-H031.yaml
trajectory:
  start:
    z_m: 0.23                # m, h
