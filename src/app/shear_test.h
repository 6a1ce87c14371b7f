// A DEM shear test of a scene's grains (scene/shear_settings.h, docs/shear-test.md): the
// grains dropped into the box, settled, struck off at shear.height_m and settled (the pile
// protocol in bed mode), then the lower half driven along +x at shear.speed_m_s over
// shear.displacement_m, its soil force sampled every shear.sample_interval_s.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "dem/grain_size_distribution.h"
#include "dem/model.h"
#include "scene/shear_box.h"
#include "scene/shear_settings.h"

namespace app {

struct ShearSample {
  double time_s = 0;          // since the shear began
  double displacement_m = 0;  // of the lower half
  double shear_N = 0;         // the soil's force against the lower half's motion (-x on it)
  double normal_N = 0;        // the soil's force down on the lower half
};

struct ShearResult {
  int grains = 0;
  int grains_above_plane = 0;
  double weight_above_N = 0;  // of the grains whose centroids lie above the plane at the start
  double weight_below_N = 0;  // of the others (box: the lower half's; plate: none)
  double area_m2 = 0;
  double specimen_unit_weight_N_m3 = 0;  // every grain's weight over length x width x height
  double preparation_time_s = 0;         // simulated: the fill, its settling, the strike-off
  double particle_steps = 0;
  std::vector<ShearSample> samples;
};

// model: the scene's engine (shapes, contact parameters; bodies are added here)
ShearResult run_shear_test(dem::Model model, const dem::GrainSizeDistribution& gsd, const scene::ShearSettings& s,
                           std::uint64_t seed, const std::function<void(const std::string&)>& progress = {});

// the normal force across the sheared plane in a sample: the lower half's load less the
// weight of the grains it carries (more than weight_above_N where grains wedge under a wall)
double plane_normal_N(const ShearResult& r, const ShearSample& q);

// the mean shear over the mean plane normal of the samples whose displacement lies in
// [from, to] (m)
double mean_ratio(const ShearResult& r, double from_m, double to_m);

}  // namespace app
