// Shared by the analysis commands (compare, diagnose): the files of a measured series
// named in one line of a report or message.
#pragma once

#include <string>
#include <vector>

namespace app {

// "a, b, c"
inline std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

}  // namespace app
