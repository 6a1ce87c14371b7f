#include "scene/data_dir.h"

#include <cstdlib>
#include <system_error>

namespace scene {

namespace fs = std::filesystem;

fs::path data_dir() {
  if (const char* env = std::getenv("BUCKETDEM_DATA_DIR"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = (exe.parent_path() / ".." / "share" / "bucketdem").lexically_normal();
    if (fs::is_directory(installed / "assets", ec)) return installed;
  }
  return BUCKETDEM_SOURCE_DATA_DIR;
}

fs::path asset_dir() { return data_dir() / "assets"; }

}  // namespace scene
