#include "app/output_space.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <system_error>

#include "app/run_cost.h"
#include "scene/atomic_file.h"

namespace app {
namespace {

// measured on the small dig (163 grains): a grain takes 1.9 kB in a snapshot's three
// files and 1.2 kB in a checkpoint; a load-cell row 155 B in forces.csv and 96 B in the
// checkpoint. Rounded up.
constexpr double kSnapshotBytesPerGrain = 2500.0;
constexpr double kCheckpointBytesPerGrain = 1500.0;
constexpr double kBytesPerRow = 300.0;

double folder_bytes(const std::filesystem::path& folder) {
  std::error_code error;
  double bytes = 0.0;
  for (auto it = std::filesystem::recursive_directory_iterator(folder, error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error))
    if (it->is_regular_file(error)) {
      const std::uintmax_t size = it->file_size(error);
      if (!error) bytes += static_cast<double>(size);
    }
  return bytes;
}

std::string megabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MB", bytes / 1e6);
  return text;
}

}  // namespace

double estimated_output_bytes(const RunSettings& s) {
  const double grains = estimate_run_cost(s).particles;
  const double rows = s.dig.duration_s / s.dig.sample_interval_s + 1.0;
  const double snapshots =
      s.dig.snapshot_interval_s > 0.0 ? std::floor(s.dig.duration_s / s.dig.snapshot_interval_s) + 1.0 : 0.0;
  // forces.csv and the checkpoint are written beside their last version: twice each
  return snapshots * grains * kSnapshotBytesPerGrain + 2.0 * (rows * kBytesPerRow + grains * kCheckpointBytesPerGrain);
}

void check_output_space(const std::filesystem::path& folder, double needed_bytes) {
  const std::filesystem::path probe = folder / ".write-probe";
  scene::write_file_atomically(probe, std::string(4096, '\0'));  // a read-only or full disk throws here
  std::error_code error;
  std::filesystem::remove(probe, error);
  const std::filesystem::space_info space = std::filesystem::space(folder, error);
  if (error) return;  // no figure to compare with: the probe has to do
  const double needed = needed_bytes - folder_bytes(folder);
  const double available = static_cast<double>(space.available);
  if (available < needed)
    throw scene::OutputError(folder.string() + ": the disk has " + megabytes(available) +
                             " free; the run writes up to about " + megabytes(needed) +
                             " there (forces.csv, snapshots, checkpoint; output.snapshot_interval_s sets the most "
                             "of it): free some space or choose another --out");
}

}  // namespace app
