// The scene's engine sections (docs/scene-format.md): time step, gravity, damping,
// neighbour skin, the soil (density, prototypes, grain size distribution) and the
// contact parameters per material pair, read into a dem::Model.
//
//   const scene::Config cfg = scene::Config::load("scenes/base.yaml", overrides);
//   scene::EngineSettings engine = scene::read_engine_settings(cfg, asset_dir / "prototypes.yaml");
//   ...other readers...
//   cfg.reject_unused();
#pragma once

#include <filesystem>

#include "dem/grain_size_distribution.h"
#include "dem/model.h"
#include "scene/config.h"

namespace scene {

// Materials of the model a scene builds. dem::kParticleMaterial (0) is the gravel's.
inline constexpr int kPlateMaterial = 1;   // bin side and end plates, pile box, gate, floor
inline constexpr int kBucketMaterial = 2;  // the bucket's parts
inline constexpr int kSymmetryMaterial = 3; // the frictionless mirror plate of a half-domain run
inline constexpr int kSceneMaterialCount = 4;

struct EngineSettings {
  dem::Model model;  // shapes and contact parameters set; no bodies yet
  dem::GrainSizeDistribution gsd;
  std::filesystem::path prototypes_file;  // the library the shapes came from
};

// Reads the top-level keys time_step_s, gravity_m_s2, global_damping, neighbour_skin_m
// and the sections soil and contact of a scene (cfg: the scene's root).
// default_prototypes_file is used when soil.prototypes is absent (the app passes the
// shipped assets/prototypes.yaml; the scene library does not know where it lives).
// Throws InputError naming the key, e.g. when time_step_s exceeds the critical step
// of the smallest particle of the GSD.
EngineSettings read_engine_settings(const Config& cfg, const std::filesystem::path& default_prototypes_file);

// read_engine_settings(...).model
dem::Model read_model(const Config& cfg, const std::filesystem::path& default_prototypes_file);

// Table II of Nezami et al. (2007) for every material pair: the defaults.
dem::ContactParameters paper_contact_parameters();

// The default GSD: 10 mm 0 %, 14 mm 50 %, 20 mm 100 % finer (D50 14 mm).
std::vector<dem::GsdPoint> default_gsd_points();

}  // namespace scene
