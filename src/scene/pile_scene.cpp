#include "scene/pile_scene.h"

#include <cstdio>
#include <fstream>
#include <iterator>

#include "dem/state_hash.h"

namespace scene {

std::string hex_key(std::uint64_t key) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(key));
  return text;
}

PileScene read_pile_scene(const Config& cfg, const std::filesystem::path& default_prototypes_file) {
  PileScene s{read_engine_settings(cfg, default_prototypes_file), read_bin(cfg), read_pile_settings(cfg), 1, 0, {}};
  s.seed = cfg.get<std::uint64_t>("seed", 1, {}, "", "seed of the pile: sizes, shapes, orientations of the particles");
  if (s.pile.height_m >= s.bin.wall_top_z_m)
    cfg.section("pile").fail("height_m", "must be below the top of the pile box (bin.wall_height_m)");
  if (s.pile.height_m * s.pile.fill_margin >= s.bin.wall_top_z_m)
    cfg.section("pile").fail("fill_margin", "fill_margin x height_m = " +
                                                format_number(s.pile.height_m * s.pile.fill_margin) +
                                                " m must be below the top of the pile box (bin.wall_height_m = " +
                                                format_number(s.bin.wall_top_z_m) + " m)");
  dem::Model& m = s.engine.model;
  for (const dem::KinematicBody& b : s.bin.bodies) m.bodies.push_back(b);
  if (s.pile.half_domain) {
    // the mirror: a slab just below y = 0 along the whole bin; particles live at y > 0
    const double t = s.bin.settings.plate_thickness_m;
    dem::KinematicBody mirror{"symmetry", {}};
    mirror.parts.push_back({"symmetry_plane",
                            box_slab({s.bin.bin_min_x_m, -t, 0.0}, {s.bin.bin_max_x_m, 0.0, s.bin.wall_top_z_m}),
                            kSymmetryMaterial});
    m.bodies.push_back(mirror);
  }
  // a particle that leaves the bin has escaped: stop the run there
  const double margin = 0.5;
  m.domain_min_m = dem::Vec3(s.bin.bin_min_x_m - margin, s.bin.inner_min_y_m - margin, s.bin.floor_z_m - margin);
  m.domain_max_m = dem::Vec3(s.bin.bin_max_x_m + margin, s.bin.inner_max_y_m + margin, s.bin.wall_top_z_m + 2.0);

  std::ifstream prototypes(s.engine.prototypes_file, std::ios::binary);
  s.key_text = std::string(kPileRecipe) + "\nseed " + std::to_string(s.seed) + "\nprototypes\n" +
               std::string(std::istreambuf_iterator<char>(prototypes), {});
  char engine[200];
  std::snprintf(engine, sizeof engine, "\ndt %.17g\ngravity %.17g %.17g %.17g\nalpha %.17g\nskin %.17g", m.dt_s,
                m.gravity_m_s2.x(), m.gravity_m_s2.y(), m.gravity_m_s2.z(), m.global_damping, m.skin_m);
  s.key_text += engine;
  for (const char* section : {"soil", "contact.particle_particle", "contact.particle_plate", "bin", "pile_box", "pile"})
    s.key_text += std::string("\n[") + section + "]\n" + cfg.section(section).canonical_text();
  s.key = dem::text_hash(s.key_text);
  return s;
}

}  // namespace scene
