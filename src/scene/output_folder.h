// Output folders made on demand, with a failure reported as an output error (exit 5)
// that names the folder, not as a bare filesystem error.
#pragma once

#include <filesystem>

namespace scene {

// create_directories(folder); throws OutputError (atomic_file.h) naming folder and the reason
void create_output_folder(const std::filesystem::path& folder);

}  // namespace scene
