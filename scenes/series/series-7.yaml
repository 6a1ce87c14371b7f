# Table I, experiment #7: pile H = 0.31 m, bucket initial elevation h = 0.12 m.
extends: ../pile-H031.yaml
trajectory:
  start:
    z_m: 0.12                # m, h
