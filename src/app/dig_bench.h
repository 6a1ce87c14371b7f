// `bucketdem bench --workload dig`: times the real run path of a scene's dig (its
// cached pile, the trajectory or operator model, the load-cell recorder; no rendering).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace app {

struct DigBenchOptions {
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // "key.path=value", as for `run --set`
  double seconds = 2.0;                // simulated dig time to time (s)
  int threads = 1;
  bool json = false;
  std::filesystem::path cache_dir = "output/cache";
};

// Makes the pile first if the cache lacks it (not timed), then runs the dig for
// options.seconds in a scratch folder and prints the figures (one JSON object on the
// last line with --json). Throws what run_scene throws.
void dig_bench(const DigBenchOptions& options);

}  // namespace app
