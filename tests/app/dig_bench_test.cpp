// `bucketdem bench --workload dig` through the binary, on the small dig: one JSON object
// on the last line with every documented field, its particle-steps those of every grain at
// every step, and the same State hash on 1 and 2 threads (the run path is deterministic).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "run_binary.h"

namespace {

using app_test::Result;
using app_test::run;

// the value of "key": in a one-line JSON object, as text ("" if absent)
std::string json_field(const std::string& json, const std::string& key) {
  const std::string quoted = "\"" + key + "\":";
  const size_t at = json.find(quoted);
  if (at == std::string::npos) return "";
  const size_t begin = at + quoted.size();
  const size_t end = json.find_first_of(",}", json[begin] == '{' ? json.find('}', begin) : begin);
  return json.substr(begin, end - begin);
}

std::string last_line(const std::string& text) {
  const size_t end = text.find_last_not_of('\n');
  const size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

TEST(DigBench, PrintsTheDocumentedJsonAndTheSameHashOnOneAndTwoThreads) {
  const std::filesystem::path cache =
      std::filesystem::temp_directory_path() / ("bucketdem-dig-bench-test-" + std::to_string(::getpid()));
  const std::string scene = std::string(BUCKETDEM_SOURCE_DIR) + "/scenes/small-dig.yaml";
  std::string hashes[2];
  for (const int threads : {1, 2}) {
    const Result r = run("bench --workload dig --scene " + scene + " --seconds 0.6 --json --threads " +
                         std::to_string(threads) + " --cache " + cache.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string json = last_line(r.output);
    for (const char* key : {"workload", "scene", "particles", "threads", "simulated_s", "wall_s", "dt_s",
                            "particle_steps_per_s", "wall_s_per_simulated_s", "contacts_per_particle",
                            "plate_contacts_per_particle", "neighbour_rebuilds", "time_split_s", "state_hash"})
      EXPECT_NE(json_field(json, key), "") << key << " in " << json;
    EXPECT_EQ(json_field(json, "workload"), "\"dig\"");
    EXPECT_EQ(std::stoi(json_field(json, "threads")), threads);
    EXPECT_NEAR(std::stod(json_field(json, "simulated_s")), 0.6, 0.01);
    const double particles = std::stod(json_field(json, "particles"));
    EXPECT_GT(particles, 50);
    // the loop's count of particle-steps: every particle at every step of the dig
    const double steps = std::stod(json_field(json, "simulated_s")) / std::stod(json_field(json, "dt_s"));
    EXPECT_NEAR(std::stod(json_field(json, "particle_steps")), particles * steps, 0.5 * particles);
    EXPECT_GT(std::stod(json_field(json, "particle_steps_per_s")), 0.0);
    EXPECT_NE(json_field(json, "time_split_s").find("\"other\""), std::string::npos) << json;
    hashes[threads - 1] = json_field(json, "state_hash");
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  std::filesystem::remove_all(cache);
}

}  // namespace
