// Shared by the analysis commands (compare, synthesize, diagnose): taking
// positional and repeatable arguments out before the strict Options parser sees
// the rest, number parsing, and loading run directories with exit-code mapping.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "analysis/simulation_run.h"
#include "app/commands.h"

namespace app {

// Removes every "name VALUE" pair from args and returns the values (an option
// that may be given many times). A trailing name without a value is left for
// Options to report.
inline std::vector<std::string> take_repeated(Args& args, const std::string& name) {
  std::vector<std::string> values;
  Args rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == name && i + 1 < args.size()) {
      values.push_back(args[++i]);
      continue;
    }
    rest.push_back(args[i]);
  }
  args = rest;
  return values;
}

// Removes and returns the arguments that are neither options nor the value of
// one of the `valued` options.
inline std::vector<std::string> take_positionals(Args& args, const std::set<std::string>& valued) {
  std::vector<std::string> positionals;
  Args rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("-", 0) == 0) {
      rest.push_back(args[i]);
      if (valued.contains(args[i]) && i + 1 < args.size()) rest.push_back(args[++i]);
      continue;
    }
    positionals.push_back(args[i]);
  }
  args = rest;
  return positionals;
}

// "a, b, c": the files of a measured series, for reports and messages
inline std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

// a finite number, or false with a message on stderr naming the option
inline bool parse_number(const std::string& option, const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    std::fprintf(stderr, "bucketdem: %s expects a number, got '%s'\n", option.c_str(), text.c_str());
    return false;
  }
  return true;
}

}  // namespace app

namespace app {

// Removes `name` and the non-option arguments after it ("--runs A B C") and returns those.
inline std::vector<std::string> take_list(Args& args, const std::string& name) {
  std::vector<std::string> values;
  Args rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == name) {
      while (i + 1 < args.size() && args[i + 1].rfind("-", 0) != 0) values.push_back(args[++i]);
      continue;
    }
    rest.push_back(args[i]);
  }
  args = rest;
  return values;
}

}  // namespace app
