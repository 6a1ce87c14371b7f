// The shear test (app/shear_test.h) on a case with a known answer: grains on a plate that
// slides beneath them, held by frictionless walls, resist with the plate's contact friction
// (they slide on it), and the plate carries their whole weight (more where grains wedge
// under a wall's foot).
#include "app/shear_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "app/run_settings.h"
#include "scene/config.h"
#include "scene/input_error.h"
#include "scene/shear_settings.h"

namespace {

const std::filesystem::path kSource(BUCKETDEM_SOURCE_DIR);

struct Measured {
  double angle_deg = 0, normal_N = 0, weight_N = 0;
};

// one layer of grains in a box 0.08 m x 0.06 m on the plate, 10 mm of travel at 0.05 m/s
Measured plate_test(double bucket_friction_deg) {
  const std::vector<std::string> sets = {"shear.height_m=0.03",
                                         "shear.length_m=0.08",
                                         "shear.width_m=0.06",
                                         "shear.displacement_m=0.01",
                                         "shear.speed_m_s=0.05",
                                         "shear.wall_height_m=0.12",
                                         "contact.particle_bucket.friction_deg=" + std::to_string(bucket_friction_deg)};
  const scene::Config cfg = scene::Config::load(kSource / "scenes/shear/plate.yaml", sets);
  const scene::ShearSettings s = scene::read_shear_settings(cfg);
  const app::RunSettings run = app::read_run_settings(cfg);
  const app::ShearResult r = app::run_shear_test(run.pile.engine.model, run.pile.engine.gsd, s, run.pile.seed);
  Measured m;
  m.angle_deg = std::atan(app::mean_ratio(r, 0.005, 0.01)) * 180.0 / std::numbers::pi;
  int n = 0;
  for (const app::ShearSample& q : r.samples)
    if (q.displacement_m >= 0.005) m.normal_N += q.normal_N, ++n;
  m.normal_N /= n;
  m.weight_N = r.weight_above_N;
  std::printf("plate at %.0f deg: %d grains, %.2f deg, plate load %.3f N, weight %.3f N\n", bucket_friction_deg,
              r.grains, m.angle_deg, m.normal_N, m.weight_N);
  return m;
}

TEST(ShearTest, GrainsSlidingOnAPlateResistWithItsContactFriction) {
  for (double friction_deg : {10.0, 20.0}) {
    const Measured m = plate_test(friction_deg);
    EXPECT_NEAR(m.angle_deg, friction_deg, 1.0);  // not the grains' 35 deg
    // the frictionless walls carry none of the weight (grains wedged under a wall's foot
    // press the plate harder: 8-30 % more in this small box)
    EXPECT_GE(m.normal_N, 0.98 * m.weight_N);
  }
}

TEST(ShearTest, BadSectionsAreRefusedNamingTheKey) {
  const auto refused = [](const std::vector<std::string>& sets, const std::string& key) {
    try {
      (void)scene::read_shear_settings(scene::Config::load(kSource / "scenes/shear/box.yaml", sets));
    } catch (const scene::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted " << sets.front();
  };
  refused({"shear.kind=ring"}, "shear.kind");
  refused({"shear.plane_height_m=0.2"}, "shear.plane_height_m");
  refused({"shear.wall_height_m=0.15"}, "shear.wall_height_m");
  refused({"shear.speed_m_s=0"}, "shear.speed_m_s");
}

}  // namespace
