# Table I, experiment #5: pile H = 0.31 m, bucket initial elevation h = 0.04 m.
extends: ../pile-H031.yaml
trajectory:
  start:
    z_m: 0.04                # m, h
