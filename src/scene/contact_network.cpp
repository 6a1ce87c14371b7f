#include "scene/contact_network.h"

#include "dem/contact_stage.h"
#include "dem/neighbour_search.h"

namespace scene {
namespace {

// a touching contact's point, normal and force (on its second body); the caller names the bodies
ContactLink link_at(const dem::ContactGeometry& g, const dem::Vec3& force_on_b_N) {
  ContactLink link;
  link.point_m = g.point_m;
  link.normal = g.normal;
  link.force_on_b_N = force_on_b_N;
  link.normal_force_N = force_on_b_N.dot(g.normal);
  return link;
}

}  // namespace

ContactNetwork contact_network(const dem::Model& model, const dem::State& state) {
  dem::State s = state;
  dem::update_world_geometry(model, s);
  dem::update_neighbour_lists(model, s);
  dem::detect_contacts(model, s);
  dem::compute_contact_forces(model, s);

  ContactNetwork net;
  net.contact_force_N.assign(s.particles.size(), dem::Vec3::Zero());
  net.angular_velocity_rad_s = s.work.angular_velocity_rad_s;
  const dem::Workspace& w = s.work;
  for (std::size_t k = 0; k < s.neighbours.particle_pairs.size(); ++k) {
    const dem::ContactGeometry& g = w.particle_contact[k];
    if (!g.touching) continue;
    const dem::ParticlePair& pair = s.neighbours.particle_pairs[k];
    ContactLink link = link_at(g, w.particle_force[k].force_on_b_N);
    link.particle_a = pair.a;
    link.particle_b = pair.b;
    net.contact_force_N[static_cast<std::size_t>(pair.a)] -= link.force_on_b_N;
    net.contact_force_N[static_cast<std::size_t>(pair.b)] += link.force_on_b_N;
    net.links.push_back(link);
  }
  for (std::size_t k = 0; k < s.neighbours.part_pairs.size(); ++k) {
    const dem::ContactGeometry& g = w.part_contact[k];
    if (!g.touching) continue;
    const dem::PartPair& pair = s.neighbours.part_pairs[k];
    ContactLink link = link_at(g, w.part_force[k].force_on_b_N);
    link.particle_a = pair.particle;
    link.body = pair.body;
    link.part = pair.part;
    net.contact_force_N[static_cast<std::size_t>(pair.particle)] -= link.force_on_b_N;
    net.links.push_back(link);
  }
  return net;
}

}  // namespace scene
