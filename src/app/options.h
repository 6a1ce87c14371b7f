// A small strict parser for subcommand options: every option is declared with
// its default and range; anything undeclared or malformed is reported.
#pragma once

#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>

#include "app/commands.h"

namespace app {

class Options {
 public:
  Options(const Args& args, const char* help) : args_(args), help_text_(help) {}

  // prints the help text if asked for
  bool help() const {
    for (const std::string& a : args_)
      if (a == "--help" || a == "-h") {
        std::fputs(help_text_, stdout);
        return true;
      }
    return false;
  }

  bool flag(const std::string& name) {
    known_.insert(name);
    for (const std::string& a : args_)
      if (a == name) return true;
    return false;
  }

  std::string text(const std::string& name, const std::string& fallback) {
    known_.insert(name);
    valued_.insert(name);
    for (size_t i = 0; i < args_.size(); ++i)
      if (args_[i] == name) {
        if (i + 1 >= args_.size()) return error(name + " needs a value"), fallback;
        return args_[i + 1];
      }
    return fallback;
  }

  long long integer(const std::string& name, long long fallback, long long lo, long long hi) {
    const std::string v = text(name, "");
    if (v.empty()) {
      if (given(name)) error(name + " expects an integer, got ''");
      return fallback;
    }
    try {
      size_t used = 0;
      const long long x = std::stoll(v, &used);
      if (used != v.size()) throw std::invalid_argument(v);
      if (x < lo || x > hi) error(name + " must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v);
      return x;
    } catch (const std::exception&) {
      error(name + " expects an integer, got '" + v + "'");
      return fallback;
    }
  }

  // whether the option was written on the command line at all
  bool given(const std::string& name) const {
    for (const std::string& a : args_)
      if (a == name) return true;
    return false;
  }

  // reports unknown options and options given twice (the second would be ignored);
  // false if anything was wrong
  bool finish() {
    std::set<std::string> seen;
    for (size_t i = 0; i < args_.size(); ++i) {
      if (!known_.contains(args_[i])) error("unknown option '" + args_[i] + "' (see --help)");
      else if (!seen.insert(args_[i]).second) error("option '" + args_[i] + "' given twice");
      if (valued_.contains(args_[i])) ++i;
    }
    return ok_;
  }

 private:
  void error(const std::string& what) {
    std::fprintf(stderr, "bucketdem: %s\n", what.c_str());
    ok_ = false;
  }

  const Args& args_;
  const char* help_text_;
  std::set<std::string> known_, valued_;
  bool ok_ = true;
};

}  // namespace app
