#include "scene/model_settings.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "dem/time_step.h"
#include "scene/bin_settings.h"
#include "scene/bucket_settings.h"
#include "scene/dig_settings.h"
#include "scene/pile_scene.h"
#include "scene/trajectory_settings.h"
#include "scene/config_range.h"
#include "scene/input_error.h"
#include "error_message.h"
#include "temp_dir.h"

namespace {

using scene::Config;
using scene::InputError;

// the readers of bucketdem run, scene by scene section (app::run_scene calls the same)
void read_every_run_section(const Config& cfg) {
  const std::filesystem::path source(BUCKETDEM_SOURCE_DIR);
  scene::read_pile_scene(cfg, source / "assets/prototypes.yaml");
  scene::read_bucket(cfg, source / "assets/bucket.obj");
  scene::read_trajectory_settings(cfg.section("trajectory"));
  scene::read_dig_settings(cfg);
}

const std::filesystem::path kSource(BUCKETDEM_SOURCE_DIR);
const std::filesystem::path kPrototypes = kSource / "assets" / "prototypes.yaml";

using scene_test::error_of;

void expect_table_ii(const dem::ContactParameters& p) {
  EXPECT_EQ(p.normal_stiffness_N_m, 1.30e5);
  EXPECT_EQ(p.shear_stiffness_N_m, 1.02e5);
  EXPECT_EQ(p.friction_deg, 35.0);
  EXPECT_EQ(p.damping_ratio, 0.02);
}

TEST(ModelSettings, DefaultsAreTableII) {
  const Config cfg = Config::parse("", "empty.yaml");
  const scene::EngineSettings e = scene::read_engine_settings(cfg, kPrototypes);
  const dem::Model& m = e.model;
  EXPECT_EQ(m.dt_s, 1.0e-4);  // not Table II's 1.216e-4 s, which is past the stable step
  EXPECT_EQ(m.gravity_m_s2, dem::Vec3(0, 0, -9.81));
  EXPECT_EQ(m.global_damping, 0.0);
  EXPECT_EQ(m.skin_m, 0.002);
  EXPECT_EQ(m.particle_density_kg_m3, 2400.0);
  EXPECT_EQ(m.shapes.size(), 6u);
  EXPECT_EQ(e.prototypes_file, kPrototypes);
  ASSERT_EQ(m.material_count, scene::kSceneMaterialCount);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) expect_table_ii(m.parameters(a, b));
  ASSERT_EQ(e.gsd.points().size(), 3u);
  EXPECT_EQ(e.gsd.min_size_m(), 0.010);
  EXPECT_EQ(e.gsd.max_size_m(), 0.020);
  EXPECT_NEAR(e.gsd.size_at_percent_m(50), 0.014, 1e-12);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(ModelSettings, ShippedBaseSceneLoads) {
  const Config cfg = Config::load(kSource / "scenes" / "base.yaml");
  // a default that does not exist: base.yaml must name its library itself
  const scene::EngineSettings e = scene::read_engine_settings(cfg, kSource / "no_such_prototypes.yaml");
  EXPECT_EQ(e.prototypes_file, kPrototypes.lexically_normal());
  EXPECT_EQ(e.model.dt_s, 1.0e-4);
  EXPECT_EQ(e.model.particle_density_kg_m3, 2400.0);
  EXPECT_EQ(e.model.shapes.size(), 6u);
  for (int b : {dem::kParticleMaterial, scene::kPlateMaterial, scene::kBucketMaterial})
    expect_table_ii(e.model.parameters(dem::kParticleMaterial, b));
  EXPECT_EQ(e.gsd.points().size(), 3u);
  EXPECT_NEAR(e.gsd.size_at_percent_m(50), 0.014, 1e-12);
  // every key written in base.yaml is one a reader asked for
  read_every_run_section(cfg);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(ModelSettings, SetOverridesChangeTheModel) {
  const std::vector<std::string> sets{
      "contact.particle_bucket.friction_deg=22", "contact.particle_plate.normal_stiffness_N_m=1e5",
      "soil.density_kg_m3=2650",                 "global_damping=0.1",
      "gravity_m_s2=[0, 0, -9.8]",               "time_step_s=3e-5",
      "soil.gsd=[{size_m: 0.005, percent_finer: 0}, {size_m: 0.011, percent_finer: 100}]"};
  const Config cfg = Config::load(kSource / "scenes" / "base.yaml", sets);
  const dem::Model m = scene::read_model(cfg, kPrototypes);
  EXPECT_EQ(m.parameters(dem::kParticleMaterial, scene::kBucketMaterial).friction_deg, 22.0);
  EXPECT_EQ(m.parameters(scene::kBucketMaterial, dem::kParticleMaterial).friction_deg, 22.0);
  EXPECT_EQ(m.parameters(dem::kParticleMaterial, dem::kParticleMaterial).friction_deg, 35.0);
  EXPECT_EQ(m.parameters(dem::kParticleMaterial, scene::kPlateMaterial).normal_stiffness_N_m, 1e5);
  EXPECT_EQ(m.parameters(dem::kParticleMaterial, scene::kPlateMaterial).friction_deg, 35.0);
  EXPECT_EQ(m.particle_density_kg_m3, 2650.0);
  EXPECT_EQ(m.global_damping, 0.1);
  EXPECT_EQ(m.gravity_m_s2, dem::Vec3(0, 0, -9.8));
  EXPECT_EQ(m.dt_s, 3e-5);
  const scene::EngineSettings e = scene::read_engine_settings(cfg, kPrototypes);
  EXPECT_EQ(e.gsd.min_size_m(), 0.005);
  EXPECT_EQ(e.gsd.max_size_m(), 0.011);
  read_every_run_section(cfg);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(ModelSettings, BucketFrictionIsSeparateFromTheGravels) {
  const Config cfg = Config::parse(
      "contact:\n"
      "  particle_particle: {friction_deg: 40}\n"
      "  particle_bucket: {friction_deg: 20, damping_ratio: 0.05}\n",
      "s.yaml");
  const dem::Model m = scene::read_model(cfg, kPrototypes);
  EXPECT_EQ(m.parameters(0, 0).friction_deg, 40.0);
  EXPECT_EQ(m.parameters(0, scene::kBucketMaterial).friction_deg, 20.0);
  EXPECT_EQ(m.parameters(0, scene::kBucketMaterial).damping_ratio, 0.05);
  EXPECT_EQ(m.parameters(0, scene::kPlateMaterial).friction_deg, 35.0);
  EXPECT_NO_THROW(cfg.reject_unused());
}

TEST(ModelSettings, UnknownKeyIsNamed) {
  const Config cfg = Config::parse("contact:\n  particle_bucket:\n    frictoin_deg: 20\n", "s.yaml");
  scene::read_model(cfg, kPrototypes);
  EXPECT_EQ(error_of([&] { cfg.reject_unused(); }),
            "s.yaml:3:5: contact.particle_bucket.frictoin_deg: unknown key (did you mean "
            "contact.particle_bucket.friction_deg?)");
}

TEST(ModelSettings, OutOfRangeValueIsNamed) {
  const Config cfg = Config::parse("soil:\n  density_kg_m3: -1\n", "s.yaml");
  EXPECT_EQ(error_of([&] { scene::read_model(cfg, kPrototypes); }),
            "s.yaml:2:18: soil.density_kg_m3: expected a number in (0, inf), got \"-1\"");
  const Config angle = Config::parse("contact: {particle_plate: {friction_deg: 90}}\n", "a.yaml");
  EXPECT_NE(error_of([&] { scene::read_model(angle, kPrototypes); })
                .find("contact.particle_plate.friction_deg: expected a number in [0, 90), got \"90\""),
            std::string::npos);
  const Config damping = Config::parse("global_damping: 1\n", "d.yaml");
  EXPECT_NE(error_of([&] { scene::read_model(damping, kPrototypes); })
                .find("global_damping: expected a number in [0, 1)"),
            std::string::npos);
}

TEST(ModelSettings, BadGsdIsNamed) {
  const Config cfg = Config::parse(
      "soil:\n"
      "  gsd:\n"
      "    - {size_m: 0.020, percent_finer: 0}\n"
      "    - {size_m: 0.010, percent_finer: 100}\n",
      "s.yaml");
  EXPECT_EQ(error_of([&] { scene::read_model(cfg, kPrototypes); }),
            "s.yaml:3:5: soil.gsd: grain sizes must increase (point 2)");
  const Config missing = Config::parse("soil:\n  gsd:\n    - {size_m: 0.02}\n", "m.yaml");
  EXPECT_NE(error_of([&] { scene::read_model(missing, kPrototypes); })
                .find("soil.gsd[0].percent_finer: missing required key"),
            std::string::npos);
}

TEST(ModelSettings, MissingPrototypeFileIsNamed) {
  const Config cfg = Config::parse("soil: {prototypes: /nonexistent/protos.yaml}\n", "s.yaml");
  EXPECT_NE(error_of([&] { scene::read_model(cfg, kPrototypes); })
                .find("s.yaml:1:20: soil.prototypes: cannot find the file '/nonexistent/protos.yaml'"),
            std::string::npos);
  const Config absent = Config::parse("", "e.yaml");
  EXPECT_NE(error_of([&] { scene::read_model(absent, "/nonexistent/default.yaml"); }).find("soil.prototypes"),
            std::string::npos);
}

TEST(ModelSettings, PrototypesResolveRelativeToTheSceneFile) {
  scene_test::TempDir dir;
  dir.write("lib/cubes.yaml", "prototypes:\n  - name: cube\n    vertices: [[0,0,0],[1,0,0],[1,1,0],[0,1,0],"
                              "[0,0,1],[1,0,1],[1,1,1],[0,1,1]]\n");
  const auto scene_file = dir.write("scenes/s.yaml", "soil: {prototypes: ../lib/cubes.yaml}\n");
  const scene::EngineSettings e = scene::read_engine_settings(Config::load(scene_file), kPrototypes);
  EXPECT_EQ(e.prototypes_file, (dir.path() / "lib/cubes.yaml").lexically_normal());
  ASSERT_EQ(e.model.shapes.size(), 1u);
  EXPECT_EQ(e.model.shapes[0].name, "cube");
}

TEST(ModelSettings, TooLargeTimeStepIsRefusedWithASuggestion) {
  // the limit the engine computes for the default soil and contacts
  const dem::Model defaults = scene::read_model(Config::parse("", "d.yaml"), kPrototypes);
  const double limit_s = dem::stable_time_step_s(defaults, 0.010);
  ASSERT_GT(limit_s, defaults.dt_s);  // the paper's step is stable
  // beta_d = 0.02: 0.98 of the undamped limit
  EXPECT_NEAR(limit_s / dem::critical_time_step_s(defaults, 0.010), 0.980, 5e-4);

  const Config at = Config::parse("time_step_s: " + scene::format_number(0.99 * limit_s) + "\n", "ok.yaml");
  EXPECT_NO_THROW(scene::read_model(at, kPrototypes));

  const Config cfg = Config::parse("time_step_s: 2.0e-4\n", "s.yaml");
  const std::string message = error_of([&] { scene::read_model(cfg, kPrototypes); });
  EXPECT_EQ(message.rfind("s.yaml:1:14: time_step_s: time step 0.0002 s exceeds the stable step ", 0), 0u)
      << message;
  std::ostringstream limit, suggestion;
  limit.precision(3);
  limit << limit_s;
  suggestion.precision(3);
  suggestion << 0.75 * limit_s;
  EXPECT_NE(message.find(limit.str() + " s"), std::string::npos) << message;
  EXPECT_NE(message.find("time_step_s: " + suggestion.str() + " (75 % of the limit)"), std::string::npos) << message;

  // a stiffer bucket contact lowers the limit below the default step
  const Config stiff = Config::parse("contact: {particle_bucket: {normal_stiffness_N_m: 1.0e6}}\n", "k.yaml");
  EXPECT_NE(error_of([&] { scene::read_model(stiff, kPrototypes); }).find("time_step_s: time step 0.0001 s"),
            std::string::npos);
  // so does a heavier dashpot: the default step, 81 % of the undamped limit, is unstable at
  // beta_d = 0.3 (limit factor 0.744), and the message says why
  const Config damped = Config::parse("contact: {particle_particle: {damping_ratio: 0.3}}\n", "b.yaml");
  const std::string damped_message = error_of([&] { scene::read_model(damped, kPrototypes); });
  EXPECT_NE(damped_message.find("times 0.744 for the contact damping"), std::string::npos) << damped_message;
  // smaller particles do too
  const Config fine = Config::parse(
      "soil: {gsd: [{size_m: 0.005, percent_finer: 0}, {size_m: 0.010, percent_finer: 100}]}\n", "f.yaml");
  EXPECT_NE(error_of([&] { scene::read_model(fine, kPrototypes); }).find("0.005 m (soil.gsd)"), std::string::npos);
}

// time_step_fraction ties the step to the critical step, so scaled grains keep a stable one
TEST(ModelSettings, AStepFractionFollowsTheGrainsCriticalStep) {
  const dem::Model defaults = scene::read_model(Config::parse("", "d.yaml"), kPrototypes);
  const double limit_s = dem::critical_time_step_s(defaults, 0.010);
  const dem::Model half = scene::read_model(Config::parse("time_step_fraction: 0.5\n", "h.yaml"), kPrototypes);
  EXPECT_DOUBLE_EQ(half.dt_s, 0.5 * limit_s);
  // grains 0.6x: a fixed step at 70 % of the default grains' limit is refused, the fraction is not
  const std::string fine = "soil: {size_scale: 0.6}\n";
  EXPECT_THROW(scene::read_model(Config::parse(fine + "time_step_s: " + scene::format_number(0.7 * limit_s) + "\n",
                                               "fixed.yaml"),
                                 kPrototypes),
               InputError);
  const dem::Model scaled = scene::read_model(Config::parse(fine + "time_step_fraction: 0.7\n", "f.yaml"), kPrototypes);
  EXPECT_LT(scaled.dt_s, 0.7 * limit_s);
  EXPECT_DOUBLE_EQ(scaled.dt_s, 0.7 * dem::critical_time_step_s(scaled, 0.006));
  // it is a fraction of the undamped limit: past the dashpot's factor it is refused, by its key
  const std::string damped = "contact: {particle_particle: {damping_ratio: 0.3}}\n";
  EXPECT_NO_THROW(scene::read_model(Config::parse(damped + "time_step_fraction: 0.7\n", "d7.yaml"), kPrototypes));
  const std::string past = error_of(
      [&] { scene::read_model(Config::parse(damped + "time_step_fraction: 0.8\n", "d8.yaml"), kPrototypes); });
  EXPECT_NE(past.find("d8.yaml:2:21: time_step_fraction: time step"), std::string::npos) << past;
  EXPECT_NE(past.find("use e.g. time_step_fraction: 0.558 (75 % of the limit)"), std::string::npos) << past;
  // it replaces a time_step_s (which a base scene sets)
  EXPECT_DOUBLE_EQ(
      scene::read_model(Config::parse("time_step_s: 1e-4\ntime_step_fraction: 0.5\n", "b.yaml"), kPrototypes).dt_s,
      0.5 * limit_s);
}

TEST(ModelSettings, EveryKeyIsDocumented) {
  const Config cfg = Config::parse("", "s.yaml");
  scene::read_model(cfg, kPrototypes);
  const std::string doc = scene_test::read_text(kSource / "docs" / "scene-format.md");
  ASSERT_FALSE(doc.empty());
  auto keys = cfg.documented_keys();
  // asked for only when the list is given
  keys.push_back({"soil.gsd[].size_m", "", "", "", "", "", true});
  keys.push_back({"soil.gsd[].percent_finer", "", "", "", "", "", true});
  ASSERT_GE(keys.size(), 20u);
  for (const auto& k : keys)
    EXPECT_NE(doc.find("`" + k.path + "`"), std::string::npos) << k.path << " is not in docs/scene-format.md";
}

}  // namespace
