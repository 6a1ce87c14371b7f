#include "scene/operator_model.h"

#include <algorithm>
#include <cmath>

#include "scene/config_range.h"

namespace scene {

const char* phase_name(OperatorPhase phase) {
  switch (phase) {
    case OperatorPhase::Push: return "push";
    case OperatorPhase::RotateLift: return "rotate_lift";
    case OperatorPhase::Hold: return "hold";
  }
  return "?";
}

OperatorModel::OperatorModel(const OperatorSettings& settings, const PlanarPose& start, double start_time_s)
    : settings_(settings), pose_(start), start_(start), time_s_(start_time_s) {}

void OperatorModel::switch_to(OperatorPhase next, std::string reason) {
  switches_.push_back({time_s_, phase_, next, std::move(reason)});
  phase_ = next;
  if (next == OperatorPhase::RotateLift) {
    lift_start_z_m_ = pivot_z_m(pose_);
    quiet_since_s_ = std::numeric_limits<double>::quiet_NaN();
  }
}

double OperatorModel::pivot_z_m(const PlanarPose& pose) const {
  // world = position + R(-pitch about y) * tool point
  return pose.z_m + settings_.pivot_x_m * std::sin(pose.pitch_rad) + settings_.pivot_z_m * std::cos(pose.pitch_rad);
}

PlanarVelocity OperatorModel::velocity_of_phase() const {
  switch (phase_) {
    case OperatorPhase::Push: return {settings_.push_speed_m_s, 0.0, 0.0};
    case OperatorPhase::RotateLift: {
      const double rate = pose_.pitch_rad < settings_.max_pitch_rad ? settings_.rotate_rate_rad_s : 0.0;
      return {0.0, settings_.lift_speed_m_s, rate};
    }
    case OperatorPhase::Hold: return {};
  }
  return {};
}

OperatorCommand OperatorModel::step(double dt_s, double horizontal_force_N) {
  // decide on what was measured now, then move
  if (phase_ == OperatorPhase::Push) {
    if (horizontal_force_N >= settings_.force_limit_N) {
      switch_to(OperatorPhase::RotateLift, "horizontal force " + format_number(horizontal_force_N) +
                                               " N reached the limit " + format_number(settings_.force_limit_N) + " N");
    } else if (pose_.x_m - start_.x_m >= settings_.max_push_distance_m) {
      switch_to(OperatorPhase::RotateLift, "push distance limit " + format_number(settings_.max_push_distance_m) +
                                               " m reached before the force limit");
    }
  }
  if (phase_ == OperatorPhase::RotateLift) {
    if (std::abs(horizontal_force_N) < settings_.separation_force_N) {
      if (std::isnan(quiet_since_s_)) quiet_since_s_ = time_s_;
    } else {
      quiet_since_s_ = std::numeric_limits<double>::quiet_NaN();
    }
    if (!std::isnan(quiet_since_s_) && time_s_ - quiet_since_s_ >= settings_.separation_time_s) {
      switch_to(OperatorPhase::Hold, "separated: horizontal force below " + format_number(settings_.separation_force_N) +
                                         " N since t = " + format_number(quiet_since_s_) + " s");
    } else if (pivot_z_m(pose_) - lift_start_z_m_ >= settings_.max_lift_m) {
      switch_to(OperatorPhase::Hold, "lift limit " + format_number(settings_.max_lift_m) + " m reached");
    }
  }

  const PlanarVelocity v = velocity_of_phase();
  OperatorCommand command{pose_, v, phase_};
  if (phase_ == OperatorPhase::RotateLift) {
    // the hinge rises (up to the lift limit) and crowds while the bucket turns about it; the
    // cutting edge follows, and its velocity over the step is the difference quotient
    const double px = settings_.pivot_x_m, pz = settings_.pivot_z_m;
    const double c0 = std::cos(pose_.pitch_rad), s0 = std::sin(pose_.pitch_rad);
    const double crowd_m_s = horizontal_force_N < settings_.force_limit_N ? settings_.crowd_speed_m_s : 0.0;
    const double hinge_x = pose_.x_m + px * c0 - pz * s0 + crowd_m_s * dt_s;
    const double hinge_z = std::min(pivot_z_m(pose_) + v.vz_m_s * dt_s, lift_start_z_m_ + settings_.max_lift_m);
    const double pitch = std::min(pose_.pitch_rad + v.pitch_rate_rad_s * dt_s,
                                  std::max(pose_.pitch_rad, settings_.max_pitch_rad));
    const double c1 = std::cos(pitch), s1 = std::sin(pitch);
    command.pose = {hinge_x - (px * c1 - pz * s1), hinge_z - (px * s1 + pz * c1), pitch};
    command.velocity = {(command.pose.x_m - pose_.x_m) / dt_s, (command.pose.z_m - pose_.z_m) / dt_s,
                        (pitch - pose_.pitch_rad) / dt_s};
  } else {
    command.pose.x_m += v.vx_m_s * dt_s;
    command.pose.z_m += v.vz_m_s * dt_s;
  }
  pose_ = command.pose;
  time_s_ += dt_s;
  return command;
}

}  // namespace scene
