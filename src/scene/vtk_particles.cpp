#include "scene/vtk_particles.h"

#include <iomanip>
#include <stdexcept>
#include <string>

#include "scene/atomic_file.h"

namespace scene {
namespace {

void check_sizes(const ParticleSnapshot& s) {
  const size_t n = s.positions_m.size();
  if (s.orientations.size() != n || s.sizes_m.size() != n || s.shape_ids.size() != n ||
      (!s.velocities_m_s.empty() && s.velocities_m_s.size() != n))
    throw std::invalid_argument("write_particles_vtp: positions, orientations, sizes, shape ids and velocities differ in length");
  for (int id : s.shape_ids)
    if (id < 0 || static_cast<size_t>(id) >= s.prototypes.size())
      throw std::invalid_argument("write_particles_vtp: shape id " + std::to_string(id) + " has no prototype");
}

// one value per face of every particle
template <typename F>
void per_face(std::ostream& out, const ParticleSnapshot& s, F value_of) {
  for (size_t p = 0; p < s.positions_m.size(); ++p) {
    const auto faces = s.prototypes[static_cast<size_t>(s.shape_ids[p])].faces().size();
    for (size_t f = 0; f < faces; ++f) out << value_of(p) << ' ';
    out << '\n';
  }
}

}  // namespace

void write_particles_vtp(const std::filesystem::path& file, const ParticleSnapshot& s) {
  check_sizes(s);
  size_t points = 0, polys = 0;
  for (int id : s.shape_ids) {
    points += s.prototypes[static_cast<size_t>(id)].vertices().size();
    polys += s.prototypes[static_cast<size_t>(id)].faces().size();
  }

  AtomicFile atomic(file);
  std::ostream& out = atomic.stream();
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "<PolyData>\n"
         "<FieldData>\n"
         "<DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">"
      << s.time_s
      << "</DataArray>\n"
         "</FieldData>\n"
         "<Piece NumberOfPoints=\""
      << points << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << polys
      << "\">\n";

  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (size_t p = 0; p < s.positions_m.size(); ++p) {
    const auto& shape = s.prototypes[static_cast<size_t>(s.shape_ids[p])];
    for (const dem::Vec3& v : shape.vertices()) {
      const dem::Vec3 w = s.positions_m[p] + s.orientations[p] * (s.sizes_m[p] * v);
      out << w.x() << ' ' << w.y() << ' ' << w.z() << '\n';
    }
  }
  out << "</DataArray>\n</Points>\n";

  out << "<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  size_t first_point = 0;
  for (size_t p = 0; p < s.positions_m.size(); ++p) {
    const auto& shape = s.prototypes[static_cast<size_t>(s.shape_ids[p])];
    for (const auto& face : shape.faces()) {
      for (int i : face) out << first_point + static_cast<size_t>(i) << ' ';
      out << '\n';
    }
    first_point += shape.vertices().size();
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  size_t offset = 0;
  for (size_t p = 0; p < s.positions_m.size(); ++p) {
    for (const auto& face : s.prototypes[static_cast<size_t>(s.shape_ids[p])].faces()) {
      offset += face.size();
      out << offset << ' ';
    }
    out << '\n';
  }
  out << "</DataArray>\n</Polys>\n";

  out << "<CellData Scalars=\"shape_id\">\n";
  out << "<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
  per_face(out, s, [](size_t p) { return p; });
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"shape_id\" format=\"ascii\">\n";
  per_face(out, s, [&](size_t p) { return s.shape_ids[p]; });
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"size_m\" format=\"ascii\">\n";
  per_face(out, s, [&](size_t p) { return s.sizes_m[p]; });
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"speed_m_s\" format=\"ascii\">\n";
  per_face(out, s, [&](size_t p) { return s.velocities_m_s.empty() ? 0.0 : s.velocities_m_s[p].norm(); });
  out << "</DataArray>\n</CellData>\n";

  out << "</Piece>\n</PolyData>\n</VTKFile>\n";
  atomic.commit();
}

}  // namespace scene
