// The contact network as VTK XML PolyData (.vtp) for ParaView: each contact a polyline from
// particle A's centroid through the contact point to particle B's centroid (two points,
// centroid and contact point, for a contact with a tool part), with cell and point data
// normal_force_N and cell data force_N (on B), particle_a and particle_b (-1: a tool). A
// Tube filter sized by normal_force_N draws the force chains. Written atomically.
#pragma once

#include <filesystem>
#include <span>

#include "dem/types.h"
#include "scene/contact_network.h"

namespace scene {

// positions_m: the particles' centroids the links index. Throws std::invalid_argument for a
// link to a particle out of range, OutputError when the file cannot be written.
void write_contacts_vtp(const std::filesystem::path& file, double time_s, const ContactNetwork& network,
                        std::span<const dem::Vec3> positions_m);

}  // namespace scene
