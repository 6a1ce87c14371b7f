#include "app/output_paths.h"

#include "scene/atomic_file.h"

namespace app {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& option, const fs::path& path, const std::string& why) {
  throw scene::OutputError(option + " " + path.string() + ": " + why);
}

// the nearest path at or above path that exists (a folder or not); empty if none
fs::path nearest_existing(fs::path path) {
  std::error_code error;
  while (!path.empty() && !fs::exists(path, error)) path = path.parent_path();
  return path;
}

}  // namespace

void require_writable_file_path(const std::string& option, const fs::path& file) {
  if (file.empty()) refuse(option, file, "an empty path");
  std::error_code error;
  if (fs::is_directory(file, error)) refuse(option, file, "is a folder, not a file");
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, error)) refuse(option, file, "the folder " + folder.string() + " does not exist");
}

void require_folder_path(const std::string& option, const fs::path& folder) {
  if (folder.empty()) refuse(option, folder, "an empty path");
  const fs::path existing = nearest_existing(folder);
  std::error_code error;
  if (!existing.empty() && !fs::is_directory(existing, error))
    refuse(option, folder, existing == folder ? "is a file, not a folder" : existing.string() + " is a file, not a folder");
}

}  // namespace app
