// Runs the built bucketdem binary with arguments and captures its output and exit code.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace app_test {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

inline Result run(const std::string& arguments) {
  Result r;
  const std::string command = std::string(BUCKETDEM_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace app_test
