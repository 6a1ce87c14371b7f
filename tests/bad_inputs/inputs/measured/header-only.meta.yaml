pile_height_m: 0.14999999999999999
initial_elevation_m: 0.0050000000000000001
gravel: synthetic
sampling_rate_Hz: 100
sign_conventions:
  horizontal_force_positive: against_motion
  vertical_force_positive: down
slope_angle_deg: 23.541288273308336
bulk_unit_weight_kN_m3: 11.591196352648206
notes: made by bucketdem synthesize --scene scenes/small-dig.yaml --seed 21; the hidden effects are in the .truth.json file beside this record
synthetic: true
