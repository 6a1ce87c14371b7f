#!/usr/bin/env bash
# The slope study of docs/validation.md (section 1): piles of scenes/slope/slice-H023.yaml
# (the paper's grains in a 0.06 m slice between frictionless side plates) for each arm and
# seed, then a table of the slope (mean +- standard error over seeds) per arm.
#
#   scripts/slope-study.sh [--jobs N] [--seeds "1 2 3 4 5"] [--arms "base damping_0.3"] [--out DIR]
#                          [--remeasure]
#
# Every pile is cached (output/cache/piles, keyed by everything that shapes it) and its
# partial checkpoint is continued, so a killed study is resumed by running it again. Each
# pile runs on one thread; --jobs piles run side by side (default 1). Writes
# DIR/ARM/seed-S/pile.json and DIR/slope-study.md (default DIR: output/slope-study).
# --remeasure writes again the pile.json of piles made before it held the surface profile
# (the cached pile is measured, not remade), and then the estimators' table
# DIR/slope-estimators.md (scripts/slope-estimators.py).
set -euo pipefail
cd "$(dirname "$0")/.."

# arm name -> scene overrides (several separated by spaces)
declare -A ARM_SETS=(
  [base]=""
  [damping_0.1]="contact.particle_particle.damping_ratio=0.1 contact.particle_plate.damping_ratio=0.1"
  [damping_0.3]="contact.particle_particle.damping_ratio=0.3 contact.particle_plate.damping_ratio=0.3"
  # the vertex-stiffness hypothesis, two ways: the volume law's normal stiffness (KN, so k_w)
  # ten times with the step over sqrt(10), KS kept; or KS a tenth, the step kept. Both bring a
  # vertex contact's normal stiffness (k_w x its small area) and KS ten times closer
  [stiff_x10]="contact.particle_particle.normal_stiffness_N_m=1.30e6 contact.particle_plate.normal_stiffness_N_m=1.30e6 time_step_s=3.845e-5"
  [soft_shear_x0.1]="contact.particle_particle.shear_stiffness_N_m=1.02e4 contact.particle_plate.shear_stiffness_N_m=1.02e4"
  [rolling_0.1]="contact.particle_particle.rolling_resistance=0.1 contact.particle_plate.rolling_resistance=0.1"
  [rolling_0.3]="contact.particle_particle.rolling_resistance=0.3 contact.particle_plate.rolling_resistance=0.3"
  # the Coulomb limit on the spring's normal force alone (the normal dashpot's kept out of
  # it), at the paper's damping and at 0.1: does the dashpot let vibrating contacts ratchet?
  [elastic_limit]="contact.particle_particle.coulomb_normal_force=elastic contact.particle_plate.coulomb_normal_force=elastic"
  [damping_0.1_elastic_limit]="contact.particle_particle.damping_ratio=0.1 contact.particle_plate.damping_ratio=0.1 contact.particle_particle.coulomb_normal_force=elastic contact.particle_plate.coulomb_normal_force=elastic"
  # piles of one of the six shapes
  [cubes]="soil.prototypes=scenes/slope/prototypes-cube.yaml"
  [tetrahedra]="soil.prototypes=scenes/slope/prototypes-tetrahedron.yaml"
  # the protocol: a fuller box before the gate goes; a final settling three times as long,
  # to criteria five times as strict (does the trimmed pile go on creeping down?)
  [fill_margin_1.3]="pile.fill_margin=1.3"
  [settle_long]="pile.settle.max_s=15 pile.settle.max_speed_m_s=0.01 pile.settle.kinetic_energy_J_kg=6e-5"
  # the friction between grains (the paper's calibration of the slope), plates kept at 35 deg
  [friction_40]="contact.particle_particle.friction_deg=40"
  [friction_45]="contact.particle_particle.friction_deg=45"
  # and on the bin's plates (the floor the flow runs out on): does the pile slide on its base?
  [friction_45_all]="contact.particle_particle.friction_deg=45 contact.particle_plate.friction_deg=45"
  [floor_friction_45]="contact.particle_plate.friction_deg=45"
  # the step: the paper's 1.216e-4 s is 98 % of the critical step of two 10 mm square pyramids
  # base to base, undamped and without rotation; an offset contact or a dashpot lowers it
  [dt_half]="time_step_s=6.08e-5"
  [dt_quarter]="time_step_s=3.04e-5"
  # the damping at a stable step (the paper's is unstable past beta_d 0.02, docs/engine.md)
  [damping_0.1_dt_half]="contact.particle_particle.damping_ratio=0.1 contact.particle_plate.damping_ratio=0.1 time_step_s=6.08e-5"
  [damping_0.3_dt_half]="contact.particle_particle.damping_ratio=0.3 contact.particle_plate.damping_ratio=0.3 time_step_s=6.08e-5"
  [friction_45_dt_half]="contact.particle_particle.friction_deg=45 time_step_s=6.08e-5"
  # a static angle, not an arrest angle: the box's contents cut to a face steeper than the
  # pile stands at before the gate goes, so that the face slumps to what the grains hold;
  # at the paper's friction and at 45 deg
  [cut_45]="pile.cut_slope_deg=45"
  [cut_45_friction_45]="pile.cut_slope_deg=45 contact.particle_particle.friction_deg=45"
  [cut_35]="pile.cut_slope_deg=35"
  [cut_31]="pile.cut_slope_deg=31"
  [cut_32]="pile.cut_slope_deg=32"
  [cut_33]="pile.cut_slope_deg=33"
  # the face cut at 35 deg in a box filled to 1.3 H: does a deeper fill before the cut change it?
  [formed_35]="pile.cut_slope_deg=35 pile.fill_margin=1.3"
  # the gate lifted, not removed in one step: the box empties under it as it rises (at the
  # half step, against dt_half)
  [gate_lift_0.5_dt_half]="pile.gate_lift_speed_m_s=0.5 time_step_s=6.08e-5"
  [gate_lift_0.1_dt_half]="pile.gate_lift_speed_m_s=0.1 time_step_s=6.08e-5"
)
ARM_ORDER="base damping_0.1 damping_0.3 elastic_limit damping_0.1_elastic_limit stiff_x10 soft_shear_x0.1 rolling_0.1 rolling_0.3 cubes tetrahedra fill_margin_1.3 settle_long friction_40 friction_45 friction_45_all floor_friction_45 dt_half dt_quarter damping_0.1_dt_half damping_0.3_dt_half friction_45_dt_half cut_45 cut_45_friction_45 cut_35 cut_31 cut_32 cut_33 formed_35 gate_lift_0.5_dt_half gate_lift_0.1_dt_half"

jobs=1
seeds="1 2 3 4 5"
arms="$ARM_ORDER"
out=output/slope-study
remeasure=0
bucketdem=${BUCKETDEM:-build/bucketdem}
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --arms) arms=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --remeasure) remeasure=1; shift ;;
    -h|--help) sed -n 2,15p "$0"; exit 0 ;;
    *) echo "slope-study.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
for arm in $arms; do
  [ -n "${ARM_SETS[$arm]+x}" ] || { echo "slope-study.sh: unknown arm '$arm' (arms: $ARM_ORDER)" >&2; exit 2; }
done

one_pile() {  # arm seed
  local dir="$out/$1/seed-$2" sets=()
  for s in ${ARM_SETS[$1]}; do sets+=(--set "$s"); done
  if [ -f "$dir/pile.json" ]; then
    [ "$remeasure" = 1 ] && ! grep -q surface_profile_m "$dir/pile.json" || return 0
    # measured again from the cache into a scratch folder; the profile joins the pile.json
    # of the run that made the pile (which keeps its wall time)
    "$bucketdem" run scenes/slope/slice-H023.yaml --pile-only --threads 1 --force --quiet --out "$dir.remeasure" \
      --set seed="$2" "${sets[@]}" > "$dir.remeasure.log" 2>&1 || { echo "pile $1 seed $2: remeasuring failed: $dir.remeasure.log" >&2; return 1; }
    python3 -c 'import json,sys; p=json.load(open(sys.argv[1])); q=json.load(open(sys.argv[2]))
assert p["key"] == q["key"], "not the same pile"
p["surface_profile_m"] = q["surface_profile_m"]; json.dump(p, open(sys.argv[1], "w"), indent=2)' "$dir/pile.json" "$dir.remeasure/pile.json"
    rm -rf "$dir.remeasure" "$dir.remeasure.log"
    return 0
  fi
  "$bucketdem" run scenes/slope/slice-H023.yaml --pile-only --threads 1 --force --out "$dir" \
    --set seed="$2" "${sets[@]}" > "$dir.log" 2>&1 || { echo "pile $1 seed $2 failed: $dir.log" >&2; return 1; }
  echo "pile $1 seed $2: $(python3 -c 'import json,sys; p=json.load(open(sys.argv[1])); print(p["particles"], "grains,", round(p["slope_deg"],2), "deg")' "$dir/pile.json")"
}

mkdir -p "$out"
running=0
status=0
for arm in $arms; do
  for seed in $seeds; do
    mkdir -p "$out/$arm"
    one_pile "$arm" "$seed" &
    running=$((running + 1))
    if [ "$running" -ge "$jobs" ]; then wait -n || status=1; running=$((running - 1)); fi
  done
done
while [ "$running" -gt 0 ]; do wait -n || status=1; running=$((running - 1)); done
python3 scripts/slope-study-table.py "$out" --arms $arms > "$out/slope-study.md"
cat "$out/slope-study.md"
if [ "$remeasure" = 1 ]; then
  python3 scripts/slope-estimators.py "$out" --arms $arms > "$out/slope-estimators.md"
  cat "$out/slope-estimators.md"
fi
exit "$status"
