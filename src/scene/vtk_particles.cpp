#include "scene/vtk_particles.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>

#include "scene/atomic_file.h"
#include "scene/vtp_header.h"
#include "scene/input_error.h"

namespace scene {
namespace {

void check_sizes(const ParticleSnapshot& s) {
  const size_t n = s.positions_m.size();
  if (s.orientations.size() != n || s.sizes_m.size() != n || s.shape_ids.size() != n ||
      (!s.velocities_m_s.empty() && s.velocities_m_s.size() != n) ||
      (!s.angular_velocities_rad_s.empty() && s.angular_velocities_rad_s.size() != n) ||
      (!s.contact_forces_N.empty() && s.contact_forces_N.size() != n))
    throw std::invalid_argument("write_particles_vtp: positions, orientations, sizes, shape ids, velocities and "
                                "contact forces differ in length");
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

// a 3-vector per face of every particle; an empty array writes zeros
void per_face_vector(std::ostream& out, const ParticleSnapshot& s, std::span<const dem::Vec3> values) {
  for (size_t p = 0; p < s.positions_m.size(); ++p) {
    const dem::Vec3 v = values.empty() ? dem::Vec3::Zero() : values[p];
    const auto faces = s.prototypes[static_cast<size_t>(s.shape_ids[p])].faces().size();
    for (size_t f = 0; f < faces; ++f) out << v.x() << ' ' << v.y() << ' ' << v.z() << ' ';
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
  write_vtp_opening(out, s.time_s);
  out << "</FieldData>\n"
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
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity_m_s\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  per_face_vector(out, s, s.velocities_m_s);
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"angular_velocity_rad_s\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  per_face_vector(out, s, s.angular_velocities_rad_s);
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"contact_force_N\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  per_face_vector(out, s, s.contact_forces_N);
  out << "</DataArray>\n</CellData>\n";

  out << "</Piece>\n</PolyData>\n</VTKFile>\n";
  atomic.commit();
}

// --- reading ------------------------------------------------------------------------
// Not a general VTK reader: it knows the layout write_particles_vtp produces (ascii
// DataArrays found by their Name, Points as the only unnamed one) and checks every
// count against the prototypes, so a file from another writer or another prototype
// library fails loudly instead of drawing wrong particles.

namespace {

class VtpText {
 public:
  VtpText(std::filesystem::path file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    const auto line = 1 + std::count(text_.begin(), text_.begin() + std::ptrdiff_t(std::min(at, text_.size())), '\n');
    throw InputError(file_.string() + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_.string() + ": " + what); }

  // position of the first '<tag' at or after from (npos if none)
  std::size_t find_tag(std::string_view tag, std::size_t from = 0) const {
    std::string open(1, '<');  // (not "<" + string: GCC 12 warns falsely, -Wrestrict)
    open += tag;
    return text_.find(open, from);
  }

  // the value of attribute name in the tag starting at tag_at
  std::string attribute(std::size_t tag_at, std::string_view name) const {
    const std::size_t end = text_.find('>', tag_at);
    std::string key(1, ' ');
    key += name;
    key += "=\"";
    const std::size_t at = text_.find(key, tag_at);
    if (at == std::string::npos || at > end) fail(tag_at, std::string("missing attribute ").append(name));
    const std::size_t start = at + key.size();
    return text_.substr(start, text_.find('"', start) - start);
  }

  // numbers of the DataArray whose tag starts at tag_at; exactly count of them
  template <typename T>
  std::vector<T> numbers(std::size_t tag_at, std::size_t count, const std::string& label) const {
    if (attribute(tag_at, "format") != "ascii") fail(tag_at, label + ": only format=\"ascii\" is read");
    const std::size_t start = text_.find('>', tag_at) + 1;
    const std::size_t end = text_.find("</DataArray>", start);
    if (end == std::string::npos) fail(tag_at, label + ": no </DataArray>");
    std::vector<T> out;
    out.reserve(count);
    const char* p = text_.data() + start;
    const char* const stop = text_.data() + end;
    while (true) {
      while (p < stop && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
      if (p == stop) break;
      T value{};
      const auto [next, ec] = std::from_chars(p, stop, value);
      if (ec != std::errc() || (next < stop && !std::isspace(static_cast<unsigned char>(*next))))
        fail(std::size_t(p - text_.data()), label + ": not a number: '" +
                                                std::string(p, std::min<std::size_t>(std::size_t(stop - p), 20)) + "'");
      if (out.size() == count) fail(std::size_t(p - text_.data()), label + ": more than " + std::to_string(count) + " values");
      out.push_back(value);
      p = next;
    }
    if (out.size() != count)
      fail(tag_at, label + ": " + std::to_string(out.size()) + " values, expected " + std::to_string(count));
    return out;
  }

  // the DataArray named name
  template <typename T>
  std::vector<T> named_array(std::string_view name, std::size_t count) const {
    std::string key = "Name=\"";
    key += name;
    key += '"';
    const std::size_t at = text_.find(key);
    if (at == std::string::npos) fail(std::string("no DataArray named ").append(name));
    return numbers<T>(text_.rfind("<DataArray", at), count, std::string("DataArray ").append(name));
  }

  std::size_t count_attribute(std::size_t tag_at, std::string_view name) const {
    const std::string v = attribute(tag_at, name);
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc() || end != v.data() + v.size()) fail(tag_at, std::string(name) + ": not a count: " + v);
    return n;
  }

 private:
  std::filesystem::path file_;
  std::string text_;
};

// the rotation R and translation t minimising sum |R local_i + t - world_i|^2 (Kabsch)
dem::Pose rigid_fit(std::span<const dem::Vec3> local, std::span<const dem::Vec3> world) {
  dem::Vec3 lc = dem::Vec3::Zero(), wc = dem::Vec3::Zero();
  for (std::size_t i = 0; i < local.size(); ++i) lc += local[i], wc += world[i];
  lc /= double(local.size());
  wc /= double(world.size());
  dem::Mat3 h = dem::Mat3::Zero();
  for (std::size_t i = 0; i < local.size(); ++i) h += (local[i] - lc) * (world[i] - wc).transpose();
  const Eigen::JacobiSVD<dem::Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  dem::Mat3 d = dem::Mat3::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;  // no reflections
  const dem::Mat3 r = svd.matrixV() * d * svd.matrixU().transpose();
  return {wc - r * lc, dem::Quat(r).normalized()};
}

}  // namespace

ParticleSnapshotData read_particles_vtp(const std::filesystem::path& file,
                                        std::span<const dem::ConvexPolyhedron> prototypes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the snapshot");
  const VtpText vtp(file, std::string(std::istreambuf_iterator<char>(in), {}));
  const std::size_t head = vtp.find_tag("VTKFile");
  if (head == std::string::npos || vtp.attribute(head, "type") != "PolyData")
    vtp.fail("not a VTK PolyData file (no <VTKFile type=\"PolyData\">)");
  const std::size_t piece = vtp.find_tag("Piece", head);
  if (piece == std::string::npos) vtp.fail("no <Piece>");
  if (vtp.find_tag("Piece", piece + 1) != std::string::npos) vtp.fail(piece, "more than one <Piece>");
  const std::size_t n_points = vtp.count_attribute(piece, "NumberOfPoints");
  const std::size_t n_polys = vtp.count_attribute(piece, "NumberOfPolys");

  ParticleSnapshotData out;
  out.time_s = vtp.named_array<double>("TIME", 1)[0];
  const std::size_t points_tag = vtp.find_tag("Points", piece);
  if (points_tag == std::string::npos) vtp.fail(piece, "no <Points>");
  const std::vector<double> xyz = vtp.numbers<double>(vtp.find_tag("DataArray", points_tag), 3 * n_points, "Points");
  const auto offsets = vtp.named_array<std::int64_t>("offsets", n_polys);
  const std::size_t corners = n_polys ? std::size_t(std::max<std::int64_t>(0, offsets.back())) : 0;
  const auto connectivity = vtp.named_array<std::int64_t>("connectivity", corners);
  const auto ids = vtp.named_array<std::int64_t>("id", n_polys);
  const auto shape_ids = vtp.named_array<int>("shape_id", n_polys);
  const auto sizes = vtp.named_array<double>("size_m", n_polys);
  const auto speeds = vtp.named_array<double>("speed_m_s", n_polys);

  // walk the cells particle by particle: each particle is its prototype's faces over
  // its prototype's vertices, the vertices right after the previous particle's
  std::size_t cell = 0, point = 0, corner = 0;
  std::vector<dem::Vec3> local, world;
  while (cell < n_polys) {
    const std::size_t particle = out.positions_m.size();
    const std::string which = "particle " + std::to_string(particle) + " (id " + std::to_string(ids[cell]) + ")";
    const int shape = shape_ids[cell];
    if (shape < 0 || std::size_t(shape) >= prototypes.size())
      vtp.fail(which + ": shape id " + std::to_string(shape) + " has no prototype (" +
               std::to_string(prototypes.size()) + " in the library)");
    const dem::ConvexPolyhedron& proto = prototypes[std::size_t(shape)];
    const std::size_t faces = proto.faces().size(), vertices = proto.vertices().size();
    if (cell + faces > n_polys || point + vertices > n_points)
      vtp.fail(which + ": the file ends inside the particle (prototype " + std::to_string(shape) + " has " +
               std::to_string(faces) + " faces, " + std::to_string(vertices) + " vertices)");
    for (std::size_t f = 0; f < faces; ++f) {
      const std::size_t c = cell + f;
      if (ids[c] != ids[cell] || shape_ids[c] != shape || sizes[c] != sizes[cell])
        vtp.fail(which + ": prototype " + std::to_string(shape) + " has " + std::to_string(faces) +
                 " faces but the particle's cell data change after " + std::to_string(f));
      const std::vector<int>& face = proto.faces()[f];
      if (offsets[c] != std::int64_t(corner + face.size()))
        vtp.fail(which + ": face " + std::to_string(f) + " does not have the " + std::to_string(face.size()) +
                 " corners of prototype " + std::to_string(shape) + " (another prototype library?)");
      for (int v : face)
        if (connectivity[corner++] != std::int64_t(point + std::size_t(v)))
          vtp.fail(which + ": face " + std::to_string(f) + " is not prototype " + std::to_string(shape) +
                   "'s (another prototype library?)");
    }
    const double size = sizes[cell];
    if (!(size > 0.0)) vtp.fail(which + ": size_m " + std::to_string(size) + " is not positive");
    local.clear();
    world.clear();
    for (std::size_t v = 0; v < vertices; ++v) {
      local.push_back(size * proto.vertices()[v]);
      world.emplace_back(xyz[3 * (point + v)], xyz[3 * (point + v) + 1], xyz[3 * (point + v) + 2]);
    }
    const dem::Pose pose = rigid_fit(local, world);
    // the writer prints 9 significant digits: residuals of a true match are ~1e-8 m
    double residual_m = 0.0;
    for (std::size_t v = 0; v < vertices; ++v)
      residual_m = std::max(residual_m, (pose.to_world(local[v]) - world[v]).norm());
    if (residual_m > 1e-6 + 1e-4 * size)
      vtp.fail(which + ": its vertices are not prototype " + std::to_string(shape) + " moved and turned (off by " +
               std::to_string(residual_m) + " m; another prototype library?)");
    out.positions_m.push_back(pose.position_m);
    out.orientations.push_back(pose.orientation);
    out.sizes_m.push_back(size);
    out.shape_ids.push_back(shape);
    out.speeds_m_s.push_back(speeds[cell]);
    cell += faces;
    point += vertices;
  }
  if (point != n_points)
    vtp.fail(std::to_string(n_points - point) + " points belong to no particle");
  return out;
}

}  // namespace scene
