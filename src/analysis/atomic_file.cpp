#include "analysis/atomic_file.h"

#include <fstream>
#include <stdexcept>

namespace analysis {

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
    write(out);
    out.flush();
    if (!out) throw std::runtime_error("error while writing " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace analysis
