# Base scene: the soil and contact values of Nezami, Hashash, Zhao & Ghaboussi (2007),
# "Simulation of front end loader bucket-soil interaction using discrete element
# method", IJNAMG 31:1147-1162, Table II. Experiment scenes extend this file and give
# only what differs. Keys, types, defaults and units: docs/scene-format.md.

# s: 82 % of the stable step of two 10 mm grains (docs/engine.md, "Time step"). Table II's
# 1.216e-4 s is past it: 98 % of the undamped critical step, beyond it once damped at 0.02
time_step_s: 1.0e-4
gravity_m_s2: [0, 0, -9.81]  # m/s^2, z up
global_damping: 0            # alpha_d, dimensionless, Table II
neighbour_skin_m: 0.002      # m, Verlet skin of the neighbour lists (not from the paper)

soil:
  density_kg_m3: 2400        # kg/m^3, Table II rho
  prototypes: ../assets/prototypes.yaml   # the six shapes of the paper's Figure 7
  # Grain size distribution by mass; size = side of the cube of equal volume (m).
  # The paper gives D50 ~ 14 mm for the simulation (about 3x the real gravel) but not
  # the curve's points: 10-20 mm log-linear through D50 = 14 mm is this project's reading.
  gsd:
    - {size_m: 0.010, percent_finer: 0}
    - {size_m: 0.014, percent_finer: 50}
    - {size_m: 0.020, percent_finer: 100}

contact:
  particle_particle:         # gravel on gravel, Table II
    normal_stiffness_N_m: 1.30e5   # N/m, KN
    shear_stiffness_N_m: 1.02e5    # N/m, KS
    friction_deg: 35               # deg, phi between particles
    damping_ratio: 0.02            # beta_d, fraction of critical
  particle_plate:            # bin side/end plates, pile box, gate, floor (material 1), Table II
    normal_stiffness_N_m: 1.30e5   # N/m
    shear_stiffness_N_m: 1.02e5    # N/m
    friction_deg: 35               # deg, Table II: friction particles-bin plates
    damping_ratio: 0.02
  particle_bucket:           # the bucket's plates (material 2)
    normal_stiffness_N_m: 1.30e5   # N/m
    shear_stiffness_N_m: 1.02e5    # N/m
    friction_deg: 35               # deg, not in Table II: the particles' value until fitted
    damping_ratio: 0.02

# The soil bin (src/scene/bin_settings.h): x along the bin (the bucket digs towards +x),
# y across, z up, floor top at z = 0, bin centred on x = 0 and y = 0.
bin:
  width_m: 0.60              # m, between the frictional side plates (paper)
  length_m: 2.0              # m, between the end walls (not from the paper)
  wall_height_m: 0.70        # m, plates above the floor (paper)
  plate_thickness_m: 0.02    # m, every slab (not from the paper)
pile_box:
  length_m: 0.40             # m, between the box's two plates: the paper's 0.4 m x 0.6 m box
  start_x_m: 0.40            # m, back plate's inner face; the gate (removed) is at 0, facing the bucket

# The pile protocol (src/scene/pile_protocol.h): drop into the box to fill_margin x H,
# remove the gate, let it flow and settle, trim every particle above H.
seed: 1                      # pile seed: sizes, shapes, orientations
pile:
  height_m: 0.23             # m, H (paper: 0.23 or 0.31)
  fill_margin: 1.10          # filled to 1.1 H before the gate goes

bucket:
  mesh: ../assets/bucket.obj # the five plates of Figure 9 (docs/bucket.md)

# The operator's joystick procedure (docs/trajectory.md); x_m absent: the bucket starts
# clearance_m in front of the pile's toe, so no simulated time is spent approaching.
trajectory:
  kind: operator
  start:
    z_m: 0.04                # m, h: cutting edge above the floor (Table I)
    pitch_deg: 0
  operator:
    push_speed_m_s: 0.05     # m/s
    force_limit_N: 200       # N, the rig's capacity
    rotate_rate_deg_s: 10    # deg/s
    lift_speed_m_s: 0.03     # m/s

dig:
  duration_s: 25             # s, the experiments last 20-24 s
  hold_s: 1.0                # s in the final hold before the run ends
output:
  sample_interval_s: 0.01    # s, 100 Hz load cells
  snapshot_interval_s: 1.0   # s between VTK snapshots
  checkpoint_interval_s: 60  # s of wall time between checkpoints
