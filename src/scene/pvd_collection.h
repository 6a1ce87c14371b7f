// ParaView data collections (.pvd): a time series of .vtp files with their physical times,
// which ParaView opens as one data set with a time slider in seconds. Written atomically.
#pragma once

#include <filesystem>
#include <span>
#include <string>

namespace scene {

struct CollectionEntry {
  double time_s = 0.0;
  std::string file;  // relative to the .pvd's folder
};

// Throws OutputError when the file cannot be written.
void write_pvd(const std::filesystem::path& file, std::span<const CollectionEntry> entries);

// The TIME field data of a .vtp from this project's writers (the head of the file is read).
// Throws InputError naming the file when it cannot be read or holds no TIME.
double read_vtp_time(const std::filesystem::path& file);

}  // namespace scene
