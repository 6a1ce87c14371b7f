// A force-and-trajectory time series of one dig: what a load-cell rig measures
// and what a simulation records, in one shape so both go through the same code.
//
// Units and signs (the paper's, see docs/measured-data.md): time in s, forces
// on the bucket in N with horizontal positive = soil resisting the push and
// vertical positive = downward; bucket position x (along the bin), z (up) in m;
// pitch in degrees.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace analysis {

// Force components, in the order of Record::force_N.
enum class Component { horizontal = 0, vertical = 1, lateral = 2 };
inline constexpr std::array<Component, 3> kAllComponents = {Component::horizontal, Component::vertical,
                                                            Component::lateral};

// the CSV quantity name of a component: fx, fz, fy
std::string_view component_column(Component c);
// a name for people: horizontal, vertical, lateral
std::string_view component_name(Component c);

// Per-component values (N unless the name says otherwise), indexed by Component.
using PerComponent = std::array<double, 3>;

struct Record {
  std::vector<double> time_s;
  // indexed by Component; the lateral series may be empty (not measured)
  std::array<std::vector<double>, 3> force_N;
  // bucket trajectory; empty for a force-only record
  std::vector<double> x_m;
  std::vector<double> z_m;
  std::vector<double> pitch_deg;

  std::size_t size() const { return time_s.size(); }
  bool has(Component c) const { return !force_N[static_cast<std::size_t>(c)].empty(); }
  bool has_trajectory() const { return !x_m.empty(); }
  std::vector<double>& force(Component c) { return force_N[static_cast<std::size_t>(c)]; }
  const std::vector<double>& force(Component c) const { return force_N[static_cast<std::size_t>(c)]; }
  // the components this record carries, in kAllComponents order
  std::vector<Component> components() const;
};

// Throws std::invalid_argument unless every present series has size() samples,
// the trajectory is complete or absent, and horizontal and vertical are present.
void check_consistent(const Record& record);

// Median time step (s) of a record with at least two samples.
double median_time_step_s(const Record& record);

}  // namespace analysis
