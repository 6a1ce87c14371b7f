#include "app/output_claim.h"

#include <system_error>

#include "scene/atomic_file.h"

namespace app {
namespace {

bool holds_a_run(const std::filesystem::path& folder) {
  for (const char* file : {"run-request.txt", "run.json", "forces.csv"})
    if (std::filesystem::exists(folder / file)) return true;
  return false;
}

}  // namespace

void claim_run_folder(const std::string& option, const std::filesystem::path& folder, bool force) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error) || std::filesystem::is_empty(folder, error)) return;
  const std::string where = option + " " + folder.string();
  if (!holds_a_run(folder))
    throw scene::OutputError(where + ": the folder is not empty and holds no run (no run.json): choose another");
  if (!force)
    throw scene::OutputError(where + ": the folder holds another run: give --force to clear it, or choose another");
  std::filesystem::remove_all(folder, error);
  if (error) throw scene::OutputError(where + ": cannot clear it: " + error.message());
}

}  // namespace app
