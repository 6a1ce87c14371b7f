// bucketdem keys: the scene schema, the keys the readers ask for with their types,
// defaults, ranges, units and meanings, as a markdown table. docs/scene-format.md's key
// tables are this table (scripts/scene-format-tables.py writes and checks them).
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/commands.h"
#include "app/run_settings.h"
#include "scene/config.h"

namespace app {
namespace {

constexpr const char* kDescription = R"(Prints every key a run reads from the scenes (docs/scene-format.md), as a markdown table:
key, type, default, range, unit and meaning, in the order the readers ask for them; keys
that only some scenes read (a CSV trajectory's file) appear once, where first read.
)";

// a table cell: pipes escaped, an empty value left empty
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

}  // namespace

int keys_command(const Args& args) {
  std::vector<std::string> scenes;
  CLI::App app(kDescription, "bucketdem keys");
  set_up_command(app, "Exit codes: 0 done, 2 bad command line, 3 bad scene file (the message names it).\n");
  app.add_option("SCENE", scenes, "the scene files")->required()->type_name("");
  if (parse_command_line(app, args)) return kExitOk;
  std::vector<scene::KeyDoc> keys;
  for (const std::string& file : scenes) {
    const scene::Config cfg = scene::Config::load(file);
    read_run_settings(cfg);
    for (const scene::KeyDoc& k : cfg.documented_keys()) {
      bool known = false;
      for (const scene::KeyDoc& seen : keys) known = known || seen.path == k.path;
      if (!known) keys.push_back(k);
    }
  }
  std::printf("| key | type | default | range | unit | meaning |\n|---|---|---|---|---|---|\n");
  for (const scene::KeyDoc& k : keys)
    std::printf("| %s | %s | %s | %s | %s | %s |\n", code(k.path).c_str(), cell(k.type).c_str(),
                cell(k.required ? "required" : k.default_value).c_str(), cell(k.range).c_str(),
                cell(k.unit).c_str(), cell(k.description).c_str());
  return kExitOk;
}

}  // namespace app
