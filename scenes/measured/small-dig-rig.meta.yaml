pile_height_m: 0.14999999999999999
initial_elevation_m: 0.059999999999999998
gravel: synthetic
sampling_rate_Hz: 100
sign_conventions:
  horizontal_force_positive: against_motion
  vertical_force_positive: down
slope_angle_deg: 7.5938530262152435
bulk_unit_weight_kN_m3: 12.386503546485443
notes: made by bucketdem synthesize --scene scenes/small-dig.yaml --seed 21 (scripts/make_demo_measurement.sh); the hidden effects are in the .truth.json file beside this record
synthetic: true
