#include "scene/model_settings.h"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/time_step.h"
#include "scene/input_error.h"
#include "scene/prototype_library.h"

namespace scene {
namespace {

// three significant digits: enough for a suggestion a user copies into a scene
std::string three_digits(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

dem::ContactParameters read_contact(const Config& c, const std::string& what) {
  const dem::ContactParameters d = paper_contact_parameters();
  dem::ContactParameters p;
  p.normal_stiffness_N_m = c.get<double>("normal_stiffness_N_m", d.normal_stiffness_N_m, Range::positive(), "N/m",
                                         std::string("KN, normal stiffness of a face contact, ") + what);
  p.shear_stiffness_N_m = c.get<double>("shear_stiffness_N_m", d.shear_stiffness_N_m, Range::positive(), "N/m",
                                        std::string("KS, shear stiffness, ") + what);
  // 90 deg would be an infinite Coulomb limit
  p.friction_deg = c.get<double>("friction_deg", d.friction_deg, Range{0.0, 90.0, true, false}, "deg",
                                 std::string("phi, Coulomb friction angle, ") + what);
  p.damping_ratio = c.get<double>("damping_ratio", d.damping_ratio, Range{0.0, 1.0, true, false}, "",
                                  std::string("beta_d, contact damping as a fraction of critical, ") + what);
  p.rolling_resistance = c.get<double>("rolling_resistance", d.rolling_resistance, Range{0.0, 1.0}, "",
                                       std::string("mu_r, rolling torque limit mu_r F_n d/2 (0: none), ") + what);
  static const std::vector<std::string> kCoulombForces = {"total", "elastic"};
  p.coulomb_on_elastic_force =
      c.get_choice("coulomb_normal_force", "total", kCoulombForces,
                   std::string("the normal force of the Coulomb limit: with the dashpot's (total) or the spring's "
                               "alone (elastic), ") + what) == "elastic";
  return p;
}

dem::GrainSizeDistribution read_gsd(const Config& soil) {
  const std::vector<Config> items = soil.list("gsd");
  std::vector<dem::GsdPoint> points;
  if (soil.has("gsd") && items.empty()) soil.fail("gsd", "an empty list; leave gsd out for the paper's curve");
  if (items.empty()) {
    points = default_gsd_points();
  } else {
    for (const Config& item : items)
      points.push_back({item.require<double>("size_m", Range::positive(), "m",
                                             "grain size (side of the cube of equal volume)"),
                        item.require<double>("percent_finer", Range{0.0, 100.0}, "%",
                                             "percent finer by mass at this size")});
  }
  // a factor on every size: the paper's cause of its vertical-force error (particle_size, docs/analysis.md)
  const double scale = soil.get<double>("size_scale", 1.0, Range{0.1, 10.0}, "",
                                        "factor on every size of the gsd (1: the sizes as given)");
  for (dem::GsdPoint& q : points) q.size_m *= scale;
  try {
    return dem::GrainSizeDistribution(std::move(points));
  } catch (const std::invalid_argument& e) {
    soil.fail("gsd", e.what());
  }
}

}  // namespace

dem::ContactParameters paper_contact_parameters() {
  // Table II of Nezami et al. (2007)
  dem::ContactParameters p;
  p.normal_stiffness_N_m = 1.30e5;
  p.shear_stiffness_N_m = 1.02e5;
  p.friction_deg = 35.0;
  p.damping_ratio = 0.02;
  return p;
}

std::vector<dem::GsdPoint> default_gsd_points() { return {{0.010, 0.0}, {0.014, 50.0}, {0.020, 100.0}}; }

EngineSettings read_engine_settings(const Config& cfg, const std::filesystem::path& default_prototypes_file) {
  dem::Model model;
  const dem::Model d;
  model.dt_s = cfg.get<double>("time_step_s", 1.0e-4, Range::positive(), "s",
                               "integration time step (the paper's 1.216e-4 s is past the stable step)");
  // wins over time_step_s, which the base scene a scene extends usually sets
  const double step_fraction = cfg.get<double>(
      "time_step_fraction", 0.0, Range{0.0, 1.0, false, true}, "",
      "replaces time_step_s by this fraction of the critical step of the smallest particles (absent: time_step_s)");
  model.gravity_m_s2 = cfg.get<dem::Vec3>("gravity_m_s2", d.gravity_m_s2, {}, "m/s^2", "gravitational acceleration");
  model.global_damping = cfg.get<double>("global_damping", 0.0, Range{0.0, 1.0, true, false}, "",
                                         "alpha_d, Cundall's local damping of net forces and torques");
  model.skin_m = cfg.get<double>("neighbour_skin_m", d.skin_m, Range::positive(), "m",
                                 "Verlet skin of the neighbour lists");

  const Config soil = cfg.section("soil");
  model.particle_density_kg_m3 = soil.get<double>("density_kg_m3", 2400.0, Range::positive(), "kg/m^3",
                                                  "density of the particles' solid");
  std::filesystem::path prototypes = default_prototypes_file;
  if (auto file = soil.get_file("prototypes", "particle prototype library (docs/engine.md)")) prototypes = *file;
  else if (!std::filesystem::is_regular_file(prototypes))
    soil.fail("prototypes", std::string("absent, and the default library '") + prototypes.string() +
                                "' does not exist");
  model.shapes = load_prototype_library(prototypes);
  if (model.shapes.empty()) soil.fail("prototypes", std::string("no prototypes in ") + prototypes.string());
  dem::GrainSizeDistribution gsd = read_gsd(soil);

  const Config contact = cfg.section("contact");
  const dem::ContactParameters pp = read_contact(contact.section("particle_particle"), "particle-particle");
  const dem::ContactParameters plate =
      read_contact(contact.section("particle_plate"), "particle-plate (bin plates, gate, floor)");
  const dem::ContactParameters bucket = read_contact(contact.section("particle_bucket"), "particle-bucket");
  model.set_material_count(kSceneMaterialCount);
  // body-body pairs never touch (kinematic bodies are not in contact with each other);
  // give them the particle values so critical_time_step_s, which scans every pair,
  // sees only the stiffnesses that are in use
  for (int a = 0; a < kSceneMaterialCount; ++a)
    for (int b = 0; b < kSceneMaterialCount; ++b) model.set_parameters(a, b, pp);
  model.set_parameters(dem::kParticleMaterial, kPlateMaterial, plate);
  model.set_parameters(dem::kParticleMaterial, kBucketMaterial, bucket);
  // the half-domain's mirror: no friction, so that it only pushes back like the other half
  dem::ContactParameters mirror = plate;
  mirror.friction_deg = 0.0;
  model.set_parameters(dem::kParticleMaterial, kSymmetryMaterial, mirror);

  // an unstable step blows the run up after minutes of work, or keeps a pile ringing that
  // should come to rest: refuse it at start-up
  const double critical_s = dem::critical_time_step_s(model, gsd.min_size_m());
  // a step tied to the grains' critical step follows them when they are scaled (e.g. by
  // diagnose's particle_size probes): a fixed one would be refused for smaller grains
  if (step_fraction > 0.0) model.dt_s = step_fraction * critical_s;
  const double limit_s = dem::stable_time_step_s(model, gsd.min_size_m());
  if (model.dt_s > limit_s) {
    const std::string damped =
        limit_s < critical_s ? ", times " + three_digits(limit_s / critical_s) + " for the contact damping" : "";
    const std::string key = step_fraction > 0.0 ? "time_step_fraction" : "time_step_s";
    const double suggestion = step_fraction > 0.0 ? 0.75 * limit_s / critical_s : 0.75 * limit_s;
    cfg.fail(key, std::string("time step ") + three_digits(model.dt_s) + " s exceeds the stable step " +
                      three_digits(limit_s) + " s (the critical step " + three_digits(critical_s) +
                      " s of the smallest particles, " + three_digits(gsd.min_size_m()) +
                      " m (soil.gsd), at the stiffest contact" + damped + "); use e.g. " + key + ": " +
                      three_digits(suggestion) + " (75 % of the limit)");
  }

  return {std::move(model), std::move(gsd), std::move(prototypes)};
}

dem::Model read_model(const Config& cfg, const std::filesystem::path& default_prototypes_file) {
  return read_engine_settings(cfg, default_prototypes_file).model;
}

}  // namespace scene
