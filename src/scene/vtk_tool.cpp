#include "scene/vtk_tool.h"

#include <iomanip>

#include "scene/atomic_file.h"
#include "scene/vtp_header.h"

namespace scene {

void write_tool_vtp(const std::filesystem::path& file, double time_s, const dem::KinematicBody& body,
                    const dem::BodyState& state) {
  std::size_t points = 0, polys = 0;
  for (const dem::KinematicPart& part : body.parts) {
    points += part.shape.vertices().size();
    polys += part.shape.faces().size();
  }
  const dem::Pose& pose = state.pose;
  const dem::Quat q = pose.orientation;
  AtomicFile atomic(file);
  std::ostream& out = atomic.stream();
  write_vtp_opening(out, time_s);
  out << "<DataArray type=\"Float64\" Name=\"position_m\" NumberOfComponents=\"3\" NumberOfTuples=\"1\" "
         "format=\"ascii\">"
      << pose.position_m.x() << ' ' << pose.position_m.y() << ' ' << pose.position_m.z() << "</DataArray>\n"
      << "<DataArray type=\"Float64\" Name=\"orientation_wxyz\" NumberOfComponents=\"4\" NumberOfTuples=\"1\" "
         "format=\"ascii\">"
      << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << "</DataArray>\n"
      << "<DataArray type=\"Float64\" Name=\"force_N\" NumberOfComponents=\"3\" NumberOfTuples=\"1\" format=\"ascii\">"
      << state.force_N.x() << ' ' << state.force_N.y() << ' ' << state.force_N.z() << "</DataArray>\n"
      << "</FieldData>\n<Piece NumberOfPoints=\"" << points
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << polys << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const dem::KinematicPart& part : body.parts)
    for (const dem::Vec3& v : part.shape.vertices()) {
      const dem::Vec3 w = pose.to_world(v);
      out << w.x() << ' ' << w.y() << ' ' << w.z() << '\n';
    }
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t first_point = 0;
  for (const dem::KinematicPart& part : body.parts) {
    for (const auto& face : part.shape.faces()) {
      for (int i : face) out << first_point + static_cast<std::size_t>(i) << ' ';
      out << '\n';
    }
    first_point += part.shape.vertices().size();
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (const dem::KinematicPart& part : body.parts)
    for (const auto& face : part.shape.faces()) out << (offset += face.size()) << ' ';
  out << "\n</DataArray>\n</Polys>\n<CellData Scalars=\"part\">\n"
         "<DataArray type=\"Int32\" Name=\"part\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < body.parts.size(); ++k)
    for (std::size_t f = 0; f < body.parts[k].shape.faces().size(); ++f) out << k << ' ';
  out << "\n</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  atomic.commit();
}

}  // namespace scene
