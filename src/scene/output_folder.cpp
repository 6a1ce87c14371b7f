#include "scene/output_folder.h"

#include "scene/atomic_file.h"

namespace scene {

void create_output_folder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw OutputError("cannot make the folder " + folder.string() + ": " + error.message());
}

}  // namespace scene
