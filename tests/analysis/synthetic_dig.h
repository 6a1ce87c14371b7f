// A noise-free dig record with known answers, shaped like the paper's
// experiments: approach in the air, horizontal penetration while the
// horizontal force ramps up to about 200 N, rotate-and-lift while the payload
// loads the vertical cell, then separation holding the payload.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/record.h"
#include "analysis/seeded_random.h"

namespace analysis::testing {

struct SyntheticDig {
  double sampling_rate_Hz = 100.0;
  double contact_s = 2.0;        // first contact, in the record's clock
  double penetration_s = 6.0;    // duration of the horizontal push
  double lift_s = 6.0;           // duration of rotate-and-lift
  double separated_s = 3.0;      // after the bucket leaves the pile
  double push_rate_m_s = 0.05;
  double pitch_rate_deg_s = 10.0;
  double lift_rate_m_s = 0.02;
  double horizontal_rise_N_s = 60.0;  // up to the rig's capacity
  double horizontal_capacity_N = 200.0;
  double payload_N = 80.0;            // final vertical force
  double start_s = 0.0;

  double lift_start_s() const { return contact_s + penetration_s; }
  double separation_s() const { return lift_start_s() + lift_s; }
  double end_s() const { return separation_s() + separated_s; }

  double horizontal_N(double t) const {
    if (t < contact_s || t >= separation_s()) return 0.0;
    const double rise = std::min(horizontal_capacity_N, horizontal_rise_N_s * (t - contact_s));
    if (t < lift_start_s()) return rise;
    // falls linearly to zero while lifting
    return rise * (1.0 - (t - lift_start_s()) / lift_s);
  }
  double vertical_N(double t) const {
    if (t < contact_s) return 0.0;
    if (t < lift_start_s()) {
      // upward (negative) while the blade is pushed under the gravel, as in the paper
      const double u = (t - contact_s) / penetration_s;
      return -40.0 * std::sin(std::numbers::pi * u);
    }
    return payload_N * std::min(1.0, (t - lift_start_s()) / lift_s);
  }

  Record make() const {
    Record r;
    const double dt = 1.0 / sampling_rate_Hz;
    const auto n = static_cast<std::size_t>(std::floor((end_s() - start_s) / dt)) + 1;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = start_s + static_cast<double>(i) * dt;
      r.time_s.push_back(t);
      r.force(Component::horizontal).push_back(horizontal_N(t));
      r.force(Component::vertical).push_back(vertical_N(t));
      const double pushed = std::clamp(t - contact_s + 1.0, 0.0, penetration_s + 1.0);  // moving 1 s before contact
      const double lifting = std::clamp(t - lift_start_s(), 0.0, lift_s + separated_s);
      r.x_m.push_back(-0.3 + push_rate_m_s * pushed);
      r.z_m.push_back(0.04 + lift_rate_m_s * lifting);
      r.pitch_deg.push_back(pitch_rate_deg_s * std::clamp(t - lift_start_s(), 0.0, lift_s));
    }
    return r;
  }
};

// adds white Gaussian noise of sigma_N to every force component present
inline void add_force_noise(Record& r, double sigma_N, std::uint64_t seed) {
  SeededRandom random(seed);
  for (Component c : r.components())
    for (double& f : r.force(c)) f += sigma_N * random.normal();
}

}  // namespace analysis::testing
