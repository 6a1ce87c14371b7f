// A run's output folder is the run's alone, and a render's the render's: one that holds
// another run (or render) is refused, so that no file of the old one (a snapshot past the
// new run's end, say) is read as the new one's, unless the user asks for it to be cleared.
#pragma once

#include <filesystem>
#include <string>

namespace app {

// Returns when folder is missing or empty. A folder that holds another run (its
// run-request.txt, run.json or forces.csv) is removed when force is set, else refused;
// a folder that holds other files is refused either way (nothing is cleared that a run
// did not write). Throws scene::OutputError naming the option and the folder.
void claim_run_folder(const std::string& option, const std::filesystem::path& folder, bool force);

// The same for `render --out`: a folder that holds only a render's images (dig-NNNN.png,
// montage.png, dig.mp4) is cleared when force is set, else refused; one that holds any
// other file is refused either way. Throws scene::OutputError naming the option and the folder.
void claim_render_folder(const std::string& option, const std::filesystem::path& folder, bool force);

}  // namespace app
