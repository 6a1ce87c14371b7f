// Writing a file so that a crash leaves either the old file or the new one,
// never half of it: write a temporary beside the target, then rename.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>

namespace analysis {

// Calls write(out) on a stream to "<path>.tmp", then renames it onto path.
// Throws std::runtime_error if the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace analysis
