// A run's output folder is the run's alone: one that holds another run is refused, so
// that no file of the old run (a snapshot past the new run's end, say) is read as the
// new run's, unless the user asks for it to be cleared.
#pragma once

#include <filesystem>
#include <string>

namespace app {

// Returns when folder is missing or empty. A folder that holds another run (its
// run-request.txt, run.json or forces.csv) is removed when force is set, else refused;
// a folder that holds other files is refused either way (nothing is cleared that a run
// did not write). Throws scene::OutputError naming the option and the folder.
void claim_run_folder(const std::string& option, const std::filesystem::path& folder, bool force);

}  // namespace app
