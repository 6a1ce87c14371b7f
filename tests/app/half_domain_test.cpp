// The half domain (pile.half_domain) end to end through the bucketdem binary, on the
// small dig: no grain crosses the symmetry plane, the lateral force is 0, the doubled
// payload is the full domain's, and the records of five half-domain piles lie within
// the scatter of five full-domain piles (`bucketdem compare`, the records made
// measured-format by `synthesize --from`).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../analysis/csv_editing.h"
#include "analysis/prediction_band.h"
#include "run_binary.h"

namespace {

using app_test::Result;
using app_test::run;

// five: a band from three replicates is too rough for a phase of 1.3 s, and records that
// agree fall outside it by chance too often
constexpr int kPiles = 5;
constexpr double kGravity_m_s2 = 9.81;

// forces.csv as columns by header name
std::map<std::string, std::vector<double>> read_columns(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = analysis::testing::split_commas(line);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = analysis::testing::split_commas(line);
    for (size_t c = 0; c < names.size() && c < cells.size(); ++c) columns[names[c]].push_back(std::stod(cells[c]));
  }
  return columns;
}

// the numbers of a VTP DataArray, found by its name (the points: by the name "")
std::vector<double> vtp_array(const std::string& text, const std::string& name) {
  const std::string pattern = name.empty() ? "<Points>\\s*<DataArray[^>]*>([^<]*)<"
                                           : "<DataArray[^>]*Name=\"" + name + "\"[^>]*>([^<]*)<";
  std::smatch m;
  std::vector<double> values;
  if (!std::regex_search(text, m, std::regex(pattern))) return values;
  std::istringstream in(m[1].str());
  for (double v = 0; in >> v;) values.push_back(v);
  return values;
}

// the lowest y (m) of a grain's centre (the mean of its polygons' corners, inside it) in
// a VTP snapshot, whose polygons carry their grain's id
double lowest_grain_centre_y_m(const std::filesystem::path& vtp) {
  std::ifstream in(vtp);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::vector<double> points = vtp_array(text, ""), ids = vtp_array(text, "id");
  const std::vector<double> connectivity = vtp_array(text, "connectivity"), offsets = vtp_array(text, "offsets");
  std::map<double, std::pair<double, int>> sum_y;  // per grain: the sum of its corners' y, their count
  for (size_t cell = 0, begin = 0; cell < offsets.size() && cell < ids.size(); begin = static_cast<size_t>(offsets[cell++]))
    for (size_t k = begin; k < static_cast<size_t>(offsets[cell]); ++k) {
      auto& [y, count] = sum_y[ids[cell]];
      y += points[3 * static_cast<size_t>(connectivity[k]) + 1];
      ++count;
    }
  double lowest = sum_y.empty() ? -1e300 : 1e300;
  for (const auto& [id, s] : sum_y) lowest = std::min(lowest, s.first / s.second);
  return lowest;
}

std::filesystem::path run_dir(const std::filesystem::path& dir, bool half, int seed) {
  std::string name = half ? "half-" : "full-";
  name += std::to_string(seed);
  return dir / name;
}

void expect_no_grain_across_the_plane(const std::filesystem::path& half_run) {
  int snapshots = 0;
  for (const auto& e : std::filesystem::directory_iterator(half_run / "snapshots")) {
    // the grains' files (beside them: the contact network, the bucket, the .pvd collections)
    const std::string name = e.path().filename().string();
    if (!name.starts_with("dig-") || e.path().extension() != ".vtp") continue;
    // corners may press into the frictionless plate (the contact's overlap), centres stay out
    EXPECT_GT(lowest_grain_centre_y_m(e.path()), 0.0) << e.path();
    ++snapshots;
  }
  EXPECT_GE(snapshots, 3) << half_run;
}

void expect_no_lateral_force(const std::filesystem::path& half_run) {
  const auto columns = read_columns(half_run / "forces.csv");
  ASSERT_FALSE(columns.at("fy_N").empty());
  for (double fy : columns.at("fy_N")) ASSERT_EQ(fy, 0.0) << half_run;
}

// the payload (kg) at the end of a run
double final_payload_kg(const std::filesystem::path& run_dir) {
  return read_columns(run_dir / "forces.csv").at("payload_kg").back();
}

// `compare --json` of the half-domain records, made measured-format with a load-cell
// gain, against the full-domain runs
std::string compare_half_with_full(const std::filesystem::path& dir, double gain) {
  std::string measured, runs;
  for (int seed = 1; seed <= kPiles; ++seed) {
    std::ostringstream name;
    name << "half-gain" << gain << "-" << seed << ".csv";
    const std::string record = (dir / name.str()).string();
    const Result s = run("synthesize --from " + run_dir(dir, true, seed).string() +
                         " --noise-N 0 --effect sensor_gain=" + std::to_string(gain) + " --out " + record);
    EXPECT_EQ(s.code, 0) << s.output;
    measured.append(" --measured ").append(record);
    runs.append(" ").append(run_dir(dir, false, seed).string());
  }
  const Result c = run("compare" + measured + runs + " --out " + (dir / "report").string() + " --json");
  EXPECT_EQ(c.code, 0) << c.output;
  return c.output;
}

// one test for the runs it shares (each test of a gtest binary is its own process)
TEST(HalfDomain, MirrorsTheFullDomainOnTheSmallDig) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("bucketdem-half-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string scene = std::string(BUCKETDEM_SOURCE_DIR) + "/scenes/small-dig.yaml";
  for (int seed = 1; seed <= kPiles; ++seed)
    for (const bool half : {false, true}) {
      const Result r = run("run " + scene + " --set seed=" + std::to_string(seed) +
                           (half ? " --set pile.half_domain=true" : "") + " --threads 1 --quiet --cache " +
                           (dir / "cache").string() + " --out " + run_dir(dir, half, seed).string());
      ASSERT_EQ(r.code, 0) << r.output;
    }
  std::vector<double> full_payload_kg, half_payload_kg, undoubled_payload_kg;
  for (int seed = 1; seed <= kPiles; ++seed) {
    expect_no_grain_across_the_plane(run_dir(dir, true, seed));
    expect_no_lateral_force(run_dir(dir, true, seed));
    full_payload_kg.push_back(final_payload_kg(run_dir(dir, false, seed)));
    half_payload_kg.push_back(final_payload_kg(run_dir(dir, true, seed)));
    undoubled_payload_kg.push_back(0.5 * half_payload_kg.back());
  }
  // the doubled payload is the full domain's, as the doubled forces are (below): the means
  // differ by less than Welch's 95 % half-width, and by more if it were not doubled
  const auto mean_of = [](const std::vector<double>& v) { return analysis::sample_moments(v).mean; };
  const double half_width_kg = analysis::mean_difference_half_width(full_payload_kg, half_payload_kg, kPiles, 0.95);
  EXPECT_LT(std::abs(mean_of(half_payload_kg) - mean_of(full_payload_kg)), half_width_kg);
  const double undoubled_half_width_kg =
      analysis::mean_difference_half_width(full_payload_kg, undoubled_payload_kg, kPiles, 0.95);
  EXPECT_GT(std::abs(mean_of(undoubled_payload_kg) - mean_of(full_payload_kg)), undoubled_half_width_kg);
  EXPECT_NE(compare_half_with_full(dir, 1.0).find("\"any_significant\": false"), std::string::npos);
  // the comparison can fail: half-domain forces left unscaled stand out
  EXPECT_NE(compare_half_with_full(dir, 0.5).find("\"any_significant\": true"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
