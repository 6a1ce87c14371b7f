// Checks, before any work, that the places a command will write to can be written:
// found late, a bad output path would cost the whole run. Both throw scene::OutputError
// naming the option and the path.
#pragma once

#include <filesystem>
#include <string>

namespace app {

// a file to be written: its folder must exist, and the file must not be a folder
void require_writable_file_path(const std::string& option, const std::filesystem::path& file);

// a folder to be made or reused: it must not be a file, nor lie under one
void require_folder_path(const std::string& option, const std::filesystem::path& folder);

}  // namespace app
