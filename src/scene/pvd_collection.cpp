#include "scene/pvd_collection.h"

#include <charconv>
#include <fstream>
#include <iomanip>

#include "scene/atomic_file.h"
#include "scene/input_error.h"

namespace scene {

void write_pvd(const std::filesystem::path& file, std::span<const CollectionEntry> entries) {
  AtomicFile atomic(file);
  std::ostream& out = atomic.stream();
  out << std::setprecision(9);  // as the .vtp files' TIME
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "<Collection>\n";
  for (const CollectionEntry& e : entries)
    out << "<DataSet timestep=\"" << e.time_s << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
  atomic.commit();
}

double read_vtp_time(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the snapshot");
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t name = head.find("Name=\"TIME\"");
  const std::size_t start = name == std::string::npos ? name : head.find('>', name);
  const std::size_t end = start == std::string::npos ? start : head.find('<', start);
  double t = 0.0;
  if (end == std::string::npos ||
      std::from_chars(head.data() + start + 1, head.data() + end, t).ptr != head.data() + end)
    throw InputError(file.string() + ": no TIME field data in its head");
  return t;
}

}  // namespace scene
