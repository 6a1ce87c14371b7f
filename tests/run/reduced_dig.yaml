# The reduced dig of the tests: the demo's pile (20-40 mm, H = 0.23 m) and an operator
# twice as quick as the demo's, so that the push, the switch at the force limit, the
# curl and lift and the hold all happen within a few simulated seconds.
extends: ../../scenes/demo.yaml
trajectory:
  operator:
    push_speed_m_s: 0.10
    force_limit_N: 600         # N: the demo's (at 200 N the bucket would hold nothing)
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
