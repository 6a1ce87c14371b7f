# The reduced dig of the tests: the demo's pile (20-40 mm, H = 0.23 m) and an operator
# twice as quick as the demo's, so that the push, the switch at the force limit, the
# curl and lift and the hold all happen within a few simulated seconds.
extends: ../../scenes/demo.yaml
trajectory:
  operator:
    push_speed_m_s: 0.10
    # N: at 200 N the bucket would hold nothing; at 600 N the switch came at 1.25 s
    # (payload 0.07-0.26 kg) or at 1.85 s (1.6 kg) as a change of 3e-8 of the bucket's
    # friction had it (force chains reach 600 N early in some runs); at 800 N
    # the same two runs switched at 2.2-2.5 s and held 2.3-3 kg
    force_limit_N: 800
    rotate_rate_deg_s: 20
    lift_speed_m_s: 0.06
    separation_time_s: 0.3
dig:
  duration_s: 10
  hold_s: 0.5
output:
  snapshot_interval_s: 2.0
render:
  enabled: false             # the renderer has its own tests; these time the physics
