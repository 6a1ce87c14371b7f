// The experiments' joystick procedure as a pure state machine (PAPER.md):
//   push:        move horizontally at push_speed until the soil's horizontal force
//                reaches force_limit (the rig's capacity, about 200 N);
//   rotate+lift: curl at rotate_rate about the hinge (pivot) while the hinge rises at
//                lift_speed, the hinge advancing at crowd_speed while the horizontal
//                force is under force_limit (0 by default: no crowd), until separated — the
//                horizontal force stays below separation_force for separation_time
//                (the payload still presses on the bucket, so the total contact force
//                is no sign of separation) — or the lift limit is reached; the curl
//                stops at max_pitch while the lift goes on;
//   hold:        keep the pose.
// Each step takes the force measured at the current pose and returns the commanded
// pose at the end of the step; the switching times are recorded.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "scene/planar_pose.h"

namespace scene {

struct OperatorSettings {
  double push_speed_m_s = 0.05;
  double force_limit_N = 200.0;            // horizontal soil force ending the push
  double max_push_distance_m = 1.0;        // ends the push even if the limit is never reached
  double rotate_rate_rad_s = 0.17453292519943295;  // 10 deg/s, curl (cutting edge up)
  double lift_speed_m_s = 0.03;
  // the hinge's forward speed during rotate+lift while the horizontal force is under
  // force_limit: a loader's operator crowds into the pile as the bucket curls
  double crowd_speed_m_s = 0.0;
  double max_pitch_rad = 1.5707963267948966;  // 90 deg: the curl stops here
  double max_lift_m = 0.5;                 // rise above the height at the switch; then hold
  double separation_force_N = 2.0;         // |horizontal force| below this counts as no soil contact
  double separation_time_s = 0.5;          // ... for this long: separated
  // The curl turns the bucket about its hinge, not about the cutting edge: turning
  // about the edge would swing the back of the bucket down into the floor. Bucket
  // frame (docs/bucket.md), m: the top of the back plate by default.
  double pivot_x_m = -0.16;
  double pivot_z_m = 0.14;
};

enum class OperatorPhase { Push, RotateLift, Hold };
const char* phase_name(OperatorPhase phase);

struct PhaseSwitch {
  double time_s;
  OperatorPhase from, to;
  std::string reason;  // "force limit 200 N reached", ...
};

struct OperatorCommand {
  PlanarPose pose;          // at the end of the step
  PlanarVelocity velocity;  // during the step
  OperatorPhase phase;      // during the step
};

class OperatorModel {
 public:
  OperatorModel(const OperatorSettings& settings, const PlanarPose& start, double start_time_s = 0.0);

  // horizontal_force_N: soil force on the bucket along x at the current time, positive
  // resisting the push (the paper's sign). Advances the time by dt_s.
  OperatorCommand step(double dt_s, double horizontal_force_N);

  OperatorPhase phase() const { return phase_; }
  double time_s() const { return time_s_; }
  const PlanarPose& pose() const { return pose_; }
  const std::vector<PhaseSwitch>& switches() const { return switches_; }
  const OperatorSettings& settings() const { return settings_; }

  // everything that changes while it runs, for checkpoints (plain data; switches apart)
  struct Progress {
    PlanarPose pose;
    double time_s = 0.0;
    OperatorPhase phase = OperatorPhase::Push;
    double lift_start_z_m = 0.0;
    double quiet_since_s = 0.0;
  };
  Progress progress() const { return {pose_, time_s_, phase_, lift_start_z_m_, quiet_since_s_}; }
  void restore(const Progress& p, std::vector<PhaseSwitch> switches) {
    pose_ = p.pose;
    time_s_ = p.time_s;
    phase_ = p.phase;
    lift_start_z_m_ = p.lift_start_z_m;
    quiet_since_s_ = p.quiet_since_s;
    switches_ = std::move(switches);
  }

 private:
  void switch_to(OperatorPhase next, std::string reason);
  PlanarVelocity velocity_of_phase() const;
  double pivot_z_m(const PlanarPose& pose) const;  // the hinge's height in the world

  OperatorSettings settings_;
  PlanarPose pose_;
  PlanarPose start_;
  double time_s_;
  OperatorPhase phase_ = OperatorPhase::Push;
  double lift_start_z_m_ = 0.0;  // the pivot's height at the switch to rotate+lift
  double quiet_since_s_ = std::numeric_limits<double>::quiet_NaN();  // start of the current low-force spell
  std::vector<PhaseSwitch> switches_;
};

}  // namespace scene
