// Reading a run directory, the effect catalogue's assignments, synthesis checks,
// the physical response's interpolation, the extended scene and the report plots.
#include <gtest/gtest.h>

#include "scene/bucket_settings.h"
#include "scene/dig_settings.h"
#include "scene/pile_scene.h"
#include "scene/trajectory_settings.h"

#include <filesystem>
#include <fstream>

#include "analysis/diagnosis_report.h"
#include "analysis/effect_catalogue.h"
#include "analysis/physical_response.h"
#include "analysis/report_figure.h"
#include "analysis/simulation_run.h"
#include "analysis/synthesis.h"
#include "render/png_io.h"
#include "surrogate_dig.h"

namespace analysis {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bucketdem-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(SimulationRun, ReadsForcesWithExtraColumnsAndRunJson) {
  const auto dir = temp_dir("run");
  testing::write_run_dir(dir, testing::surrogate_simulation_run({}, 3, {"soil.density_kg_m3=2500"}));
  const SimulationRun run = load_run(dir);
  EXPECT_TRUE(run.warnings.empty()) << "the simulation's own columns are known: " << run.warnings.front().to_string();
  EXPECT_EQ(run.record.size(), testing::surrogate_run({}, 3).size());
  EXPECT_TRUE(run.record.has_trajectory());
  EXPECT_TRUE(run.record.has(Component::lateral));
  EXPECT_EQ(run.metadata.seed, 3);
  EXPECT_EQ(run.metadata.scene_hash, "abc123");
  ASSERT_TRUE(run.metadata.pile.bulk_unit_weight_kN_m3.has_value());
  EXPECT_NEAR(*run.metadata.pile.bulk_unit_weight_kN_m3, 14.0, 0.3);
  EXPECT_EQ(override_value(run.metadata, "soil.density_kg_m3"), "2500");
  EXPECT_FALSE(override_value(run.metadata, "soil.density").has_value());
  std::filesystem::remove_all(dir);
}

// a run's forces are N by construction: a wedged grain's 2.5 kN is not kN written as N (the
// unit check a measurement gets)
TEST(SimulationRun, ReadsARunWhoseForceIsBeyondTheMeasurementsUnitCheck) {
  const auto dir = temp_dir("strongrun");
  testing::write_run_dir(dir, testing::surrogate_simulation_run({}, 3));
  std::ofstream(dir / "forces.csv") << "time_s,fx_N,fz_N,x_m,z_m,pitch_deg\n0,0,0,0,0,0\n0.01,2500,-40,0.01,0,0\n"
                                       "0.02,30,-2,0.02,0,0\n";
  EXPECT_EQ(load_run(dir).record.force(Component::horizontal)[1], 2500.0);
  std::filesystem::remove_all(dir);
}

// compare and diagnose took a killed run's first seconds as a whole dig
TEST(SimulationRun, AnUnfinishedRunIsRefused) {
  const auto dir = temp_dir("unfinished");
  testing::write_run_dir(dir, testing::surrogate_simulation_run({}, 3));
  std::ifstream in(dir / "run.json");
  std::string json((std::istreambuf_iterator<char>(in)), {});
  json.insert(json.find('{') + 1, "\"complete\": false, ");
  std::ofstream(dir / "run.json") << json;
  try {
    load_run(dir);
    ADD_FAILURE() << "an unfinished run was read";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"complete\": false"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(SimulationRun, BadFilesNameTheFileRowAndColumn) {
  const auto dir = temp_dir("badrun");
  testing::write_run_dir(dir, testing::surrogate_simulation_run({}, 3));
  {
    std::ifstream in(dir / "forces.csv");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::size_t third_line = text.find('\n', text.find('\n', text.find('\n') + 1) + 1);
    text.replace(text.find(',', third_line + 1) + 1, 1, "x");  // row 4, column 2 now starts with x
    std::ofstream(dir / "forces.csv") << text;
  }
  try {
    load_run(dir);
    FAIL() << "a bad cell must be reported";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("forces.csv row 4, column 2 (fx_N)"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "forces.csv") << "time_s,fx_N,fz_N,x_m,z_m,pitch_deg\n0,0,0,0,0,0\n0.01,0,0,0,0,0\n0.02,0,0,0,0,0\n";
  std::ofstream(dir / "run.json") << "{\"seed\": \"one\"";
  try {
    load_run(dir);
    FAIL() << "broken JSON must be reported";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(EffectCatalogue, NamesEachEffectOnceAndReadsTheNamesBack) {
  ASSERT_EQ(effect_catalogue().size(), 10u);
  for (const EffectInfo& e : effect_catalogue()) {
    EXPECT_EQ(e.name, effect_name(e.id));
    EXPECT_EQ(effect_from_name(e.name), e.id) << e.name;
    EXPECT_EQ(find_effect(e.name), &e);
  }
  EXPECT_EQ(effect_name(Effect::interface_friction), "interface_friction");
  EXPECT_TRUE(is_effect("time_lag", Effect::time_lag));
  EXPECT_FALSE(is_effect("time_lag", Effect::sensor_gain));
  EXPECT_FALSE(effect_from_name("sensor_offset.fx"));
  EXPECT_FALSE(is_effect("", Effect::spikes));
}

TEST(EffectCatalogue, HasTheIssueNamesAndParsesAssignments) {
  for (const char* name : {"particle_size", "interface_friction", "rolling_resistance", "density", "bucket_geometry",
                           "bin_width", "sensor_offset", "sensor_gain", "time_lag", "spikes"})
    EXPECT_NE(find_effect(name), nullptr) << name;
  EXPECT_EQ(scene_override(*find_effect("interface_friction"), 25), "contact.particle_bucket.friction_deg=25");
  // particle_size is a factor on the scene's own size scale; the others are absolute
  const EffectInfo& size = *find_effect("particle_size");
  EXPECT_EQ(scene_override(size, 0.7, 2.0), "soil.size_scale=1.4");
  EXPECT_EQ(scene_override(*find_effect("interface_friction"), 25, 30.0), "contact.particle_bucket.friction_deg=25");
  const std::vector<std::pair<std::string, double>> scene{{"particle_size", 3.0}, {"interface_friction", 30.0}};
  EXPECT_EQ(model_value(size, scene), 1.0);
  EXPECT_EQ(scene_key_value(size, scene), 3.0);
  EXPECT_EQ(model_value(*find_effect("interface_friction"), scene), 30.0);
  EXPECT_EQ(model_value(*find_effect("density"), scene), 2400.0) << "absent: the catalogue's baseline";
  // probes: factors for a relative effect, shifted with the scene's value otherwise, in range
  EXPECT_EQ(probe_values_for(size, 1.0), (std::vector<double>{0.6, 1.3}));
  // finer grains cost about size^-4: no probe below particle_size's floor of 0.5, though its fit
  // may reach 0.3
  EffectInfo finer = size;
  finer.probe_values = {0.3, 1.3};
  EXPECT_EQ(probe_values_for(finer, 1.0), (std::vector<double>{0.5, 1.3}));
  EXPECT_EQ(size.min, 0.3);
  EXPECT_EQ(probe_values_for(*find_effect("interface_friction"), 30.0), (std::vector<double>{20.0, 40.0}));
  EXPECT_EQ(probe_values_for(*find_effect("interface_friction"), 10.0), (std::vector<double>{5.0, 20.0}));
  // at the range's edge the low probe would clamp onto the model's own value: no run repeated
  EXPECT_EQ(probe_values_for(*find_effect("interface_friction"), 5.0), (std::vector<double>{15.0}));
  // every physical effect marked implemented is a key the scene readers of `bucketdem run`
  // accept, at each probe value (a misspelt or unread key would fail reject_unused)
  const std::filesystem::path source(BUCKETDEM_SOURCE_DIR);
  for (const EffectInfo& e : effect_catalogue()) {
    if (e.kind != EffectKind::physical || !e.implemented) continue;
    for (double probe : e.probe_values) {
      const std::string set = scene_override(e, probe);
      // a step small enough for the finest probe's particles
      const std::vector<std::string> sets{set, "time_step_s=5e-5"};
      const scene::Config cfg = scene::Config::load(source / "scenes/base.yaml", sets);
      EXPECT_NO_THROW({
        scene::read_pile_scene(cfg, source / "assets/prototypes.yaml");
        scene::read_bucket(cfg, source / "assets/bucket.obj");
        scene::read_trajectory_settings(cfg.section("trajectory"));
        scene::read_dig_settings(cfg);
        cfg.reject_unused();
      }) << set;
    }
  }
  const EffectAssignment a = parse_effect_assignment("sensor_offset.fz=-3.5");
  EXPECT_EQ(a.name, "sensor_offset");
  EXPECT_EQ(a.component, "fz");
  EXPECT_DOUBLE_EQ(a.value, -3.5);
  EXPECT_THROW(parse_effect_assignment("sensor_gian=1.1"), std::invalid_argument);
  try {
    parse_effect_assignment("sensor_gian=1.1");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean sensor_gain"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_effect_assignment("sensor_gain=abc"), std::invalid_argument);
  EXPECT_THROW(parse_effect_assignment("sensor_gain=9"), std::invalid_argument) << "out of range";
  EXPECT_THROW(parse_effect_assignment("sensor_gain.fx=1.1"), std::invalid_argument);
}

TEST(Synthesis, RefusesAPhysicalEffectTheRunWasNotMadeWith) {
  SimulationRun run = testing::surrogate_simulation_run({}, 2);
  run.directory = "some-run";
  SynthesisOptions o;
  o.effects.push_back(parse_effect_assignment("interface_friction=25"));
  try {
    synthesize(run, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--set contact.particle_bucket.friction_deg=25"), std::string::npos) << e.what();
  }
  run.metadata.overrides = {"contact.particle_bucket.friction_deg=25"};
  const SyntheticMeasurement m = synthesize(run, o);
  EXPECT_TRUE(m.metadata.synthetic);
  EXPECT_NEAR(m.record.time_s.front(), 0.0, 1e-12) << "the rig's clock starts with the record";
  EXPECT_NE(m.truth.dump().find("interface_friction"), std::string::npos);
}

// exact for a quadratic response, whatever the probe spacing
TEST(PhysicalResponse, QuadraticResponseIsInterpolatedExactly) {
  auto force = [](double theta) { return 3.0 + 2.0 * theta - 0.5 * theta * theta; };
  auto record = [&](double theta) {
    Record r;
    r.time_s = {0.0, 0.01};
    r.force(Component::horizontal) = {force(theta), 2 * force(theta)};
    r.force(Component::vertical) = {0.0, force(theta)};
    return r;
  };
  PhysicalResponse p;
  p.baseline = 1.0;
  p.add(1.0, force_difference(record(1.0), record(1.0)));
  p.add(0.2, force_difference(record(0.2), record(1.0)));
  p.add(2.5, force_difference(record(2.5), record(1.0)));
  for (double theta : {0.0, 0.7, 1.9, 3.0})
    EXPECT_NEAR(p.delta_at(theta).force(Component::horizontal)[1], 2 * (force(theta) - force(1.0)), 1e-9);
}

TEST(DiagnosisReport, ExtendedSceneNestsKeysAndSharesSections) {
  const std::string text = extended_scene_text("/x/scenes/small-dig.yaml", "/x/out/extended.yaml",
                                               {"contact.particle_bucket.friction_deg=25", "contact.particle_particle.rolling_resistance=0.1",
                                                "soil.density_kg_m3=2600"});
  EXPECT_NE(text.find("extends: ../scenes/small-dig.yaml"), std::string::npos) << text;
  EXPECT_EQ(text.find("contact:"), text.rfind("contact:")) << "one contact section:\n" << text;
  EXPECT_NE(text.find("friction_deg: 25"), std::string::npos) << text;
}

TEST(ReportFigure, DrawsLinesBandsAndText) {
  const auto dir = temp_dir("figure");
  plot::Figure f;
  f.title = "test";
  plot::Panel p;
  p.y_title = "force (N)";
  std::vector<double> t, v, lo, hi;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(0.1 * i);
    v.push_back(std::sin(0.1 * i) * 100);
    lo.push_back(v.back() - 10);
    hi.push_back(v.back() + 10);
  }
  p.bands.push_back({"band", t, lo, hi, plot::kSimulatedColour, 0.3});
  p.lines.push_back({"line", t, v, plot::kMeasuredColour, 2.0, 0.0});
  f.panels = {p};
  f.phases = {{Phase::penetration, 2.0, 5.0}};
  plot::draw_figure(f, (dir / "f.png").string());
  const render::Image image = render::read_png((dir / "f.png").string());
  EXPECT_EQ(image.width, 1200);
  std::size_t dark = 0, tinted = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const render::Rgba8 c = image.at(x, y);
      dark += c[0] < 80 && c[1] < 80 && c[2] < 80;
      tinted += c[2] > c[0] + 20;  // the blue band and the penetration shading
    }
  EXPECT_GT(dark, 2000u) << "the line, the frame and the text";
  EXPECT_GT(tinted, 20000u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace analysis
