#include <gtest/gtest.h>

#include <cmath>

#include "scene/csv_writer.h"
#include "scene/json_value.h"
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

TEST(JsonValue, DumpsNestedValuesInOrder) {
  auto run = scene::JsonValue::object();
  run.set("scene", "scenes/demo.yaml")
      .set("seed", std::uint64_t{42})
      .set("threads", 2)
      .set("wall_time_s", 12.5)
      .set("ok", true)
      .set("note", "a \"quoted\"\nline")
      .set("nan", std::nan(""))
      .set("pile", scene::JsonValue::object().set("particles", 15144).set("slope_deg", 31.0))
      .set("switches", scene::JsonValue::array({1.5, 9.25}));
  EXPECT_EQ(run.dump(0),
            "{\"scene\":\"scenes/demo.yaml\",\"seed\":42,\"threads\":2,\"wall_time_s\":12.5,\"ok\":true,"
            "\"note\":\"a \\\"quoted\\\"\\nline\",\"nan\":null,\"pile\":{\"particles\":15144,\"slope_deg\":31},"
            "\"switches\":[1.5,9.25]}");
  EXPECT_EQ(scene::JsonValue::object().set("a", scene::JsonValue::array({1})).dump(2), "{\n  \"a\": [\n    1\n  ]\n}\n");
  EXPECT_THROW(scene::JsonValue(1.0).set("x", 1), std::logic_error);
}

}  // namespace
