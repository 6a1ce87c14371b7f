#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "scene/csv_writer.h"
#include "scene/input_error.h"
#include "scene/json_file.h"
#include "temp_dir.h"

namespace {

TEST(CsvWriter, HeaderCommentsAndExactNumbers) {
  scene_test::TempDir dir;
  const auto file = dir.path() / "forces.csv";
  scene::CsvWriter csv(file, {"time_s", "time_abs_s", "fx_N", "fz_N"}, {"forces on the bucket, z down"});
  csv.row({0.0, 1.5, 12.25, -0.1});
  csv.save();
  EXPECT_EQ(scene_test::read_text(file), "# forces on the bucket, z down\ntime_s,time_abs_s,fx_N,fz_N\n0,1.5,12.25,-0.1\n");
  csv.row({0.01, 1.51, 1e-7, 1.0 / 3.0});
  // not on disk until the next save
  EXPECT_EQ(scene_test::read_text(file).find("0.01,"), std::string::npos);
  csv.save();
  const std::string text = scene_test::read_text(file);
  EXPECT_NE(text.find("0.01,1.51,1e-07,0.3333333333333333\n"), std::string::npos) << text;
  EXPECT_EQ(std::stod(text.substr(text.rfind(',') + 1)), 1.0 / 3.0);  // reads back exactly
  EXPECT_EQ(csv.rows(), 2u);
  EXPECT_THROW(csv.row({1.0}), std::invalid_argument);
}

TEST(JsonText, KeepsKeyOrderExactNumbersAndWritesNonFiniteAsNull) {
  scene::Json run{{"scene", "scenes/demo.yaml"}, {"seed", std::uint64_t{42}}, {"threads", 2}};
  run["wall_time_s"] = 0.1 + 0.2;
  run["ok"] = true;
  run["note"] = "a \"quoted\"\nline";
  run["nan"] = std::nan("");
  run["pile"] = scene::Json{{"particles", 15144}, {"slope_deg", 31.5}};
  run["switches"] = scene::Json::array({1.5, 9.25});
  EXPECT_EQ(scene::json_text(run, 0),
            "{\"scene\":\"scenes/demo.yaml\",\"seed\":42,\"threads\":2,\"wall_time_s\":0.30000000000000004,\"ok\":true,"
            "\"note\":\"a \\\"quoted\\\"\\nline\",\"nan\":null,\"pile\":{\"particles\":15144,\"slope_deg\":31.5},"
            "\"switches\":[1.5,9.25]}");
  EXPECT_EQ(scene::json_text(scene::Json{{"a", scene::Json::array({1})}}), "{\n  \"a\": [\n    1\n  ]\n}");
  // a path that is not UTF-8 is written with U+FFFD, not refused
  EXPECT_EQ(scene::json_text(scene::Json("dir\xff")), "\"dir\xef\xbf\xbd\"");
}

TEST(ReadJsonFile, ReadsBackWhatWasWrittenAndNamesTheFileInErrors) {
  scene_test::TempDir dir;
  const std::filesystem::path file = dir.path() / "run.json";
  const scene::Json written{{"state_hash", "00ff00ff00ff00ff"}, {"dt_s", 1.0 / 3.0}, {"steps", 12}};
  std::ofstream(file) << scene::json_text(written) << "\n";
  EXPECT_EQ(scene::read_json_file(file), written);
  std::ofstream(file) << "{\"complete\": tru";
  try {
    scene::read_json_file(file);
    FAIL() << "broken JSON must be refused";
  } catch (const scene::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": not valid JSON: parse error at line 1, column 17"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(scene::read_json_file(dir.path() / "missing.json"), scene::InputError);
}

}  // namespace
