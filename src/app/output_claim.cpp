#include "app/output_claim.h"

#include <regex>
#include <system_error>
#include <vector>

#include "scene/atomic_file.h"

namespace app {
namespace {

bool holds_a_run(const std::filesystem::path& folder) {
  for (const char* file : {"run-request.txt", "run.json", "forces.csv"})
    if (std::filesystem::exists(folder / file)) return true;
  return false;
}

// a file `bucketdem render` writes (render_command.cpp), or its temporary copy that a killed
// render leaves (NAME.tmp of a PNG, dig.mp4.tmp.mp4)
bool render_output(const std::filesystem::path& file) {
  static const std::regex kNames(R"((dig-[0-9]{4,}\.png|montage\.png)(\.tmp)?|dig\.mp4(\.tmp\.mp4)?)");
  return std::regex_match(file.filename().string(), kNames);
}

}  // namespace

void claim_render_folder(const std::string& option, const std::filesystem::path& folder, bool force) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error) || std::filesystem::is_empty(folder, error)) return;
  const std::string where = option + " " + folder.string();
  std::vector<std::filesystem::path> images;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(folder)) {
    if (!entry.is_regular_file() || !render_output(entry.path()))
      throw scene::OutputError(where + ": the folder holds " + entry.path().filename().string() +
                               ", which no render writes: choose another");
    images.push_back(entry.path());
  }
  if (!force)
    throw scene::OutputError(where + ": the folder holds an earlier render's images: give --force to clear them, or "
                             "choose another");
  for (const std::filesystem::path& image : images)
    if (!std::filesystem::remove(image, error) && error)
      throw scene::OutputError(where + ": cannot clear " + image.filename().string() + ": " + error.message());
}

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
