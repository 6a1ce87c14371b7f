#include "scene/vtk_contacts.h"

#include <iomanip>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/atomic_file.h"
#include "scene/vtp_header.h"

namespace scene {

void write_contacts_vtp(const std::filesystem::path& file, double time_s, const ContactNetwork& network,
                        std::span<const dem::Vec3> positions_m) {
  const auto centroid = [&](int particle) {
    if (particle < 0 || static_cast<std::size_t>(particle) >= positions_m.size())
      throw std::invalid_argument("write_contacts_vtp: a contact names particle " + std::to_string(particle) + " of " +
                                  std::to_string(positions_m.size()));
    return positions_m[static_cast<std::size_t>(particle)];
  };
  // the polylines' points, and each point's contact
  std::vector<dem::Vec3> points;
  std::vector<std::size_t> point_link, offsets;
  for (std::size_t k = 0; k < network.links.size(); ++k) {
    const ContactLink& link = network.links[k];
    points.push_back(centroid(link.particle_a));
    points.push_back(link.point_m);
    if (link.particle_b >= 0) points.push_back(centroid(link.particle_b));
    point_link.resize(points.size(), k);
    offsets.push_back(points.size());
  }

  AtomicFile atomic(file);
  std::ostream& out = atomic.stream();
  write_vtp_opening(out, time_s);
  out << "</FieldData>\n<Piece NumberOfPoints=\"" << points.size()
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << network.links.size()
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const dem::Vec3& x : points) out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  out << "</DataArray>\n</Points>\n";
  out << "<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < points.size(); ++i) out << i << (i + 1 == points.size() ? "\n" : " ");
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t o : offsets) out << o << ' ';
  out << "\n</DataArray>\n</Lines>\n";
  out << "<PointData Scalars=\"normal_force_N\">\n"
         "<DataArray type=\"Float64\" Name=\"normal_force_N\" format=\"ascii\">\n";
  for (std::size_t k : point_link) out << network.links[k].normal_force_N << ' ';
  out << "\n</DataArray>\n</PointData>\n";
  out << "<CellData Scalars=\"normal_force_N\">\n"
         "<DataArray type=\"Float64\" Name=\"normal_force_N\" format=\"ascii\">\n";
  for (const ContactLink& link : network.links) out << link.normal_force_N << ' ';
  out << "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"force_N\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const ContactLink& link : network.links)
    out << link.force_on_b_N.x() << ' ' << link.force_on_b_N.y() << ' ' << link.force_on_b_N.z() << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"particle_a\" format=\"ascii\">\n";
  for (const ContactLink& link : network.links) out << link.particle_a << ' ';
  out << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"particle_b\" format=\"ascii\">\n";
  for (const ContactLink& link : network.links) out << link.particle_b << ' ';
  out << "\n</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  atomic.commit();
}

}  // namespace scene
