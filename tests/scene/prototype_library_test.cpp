// The prototype library's reader refuses, with the file and line, what the hull cannot
// take: non-finite coordinates (a segfault in the hull before), a non-finite weight and
// more points than the hull's brute force is meant for.
#include "scene/prototype_library.h"

#include <gtest/gtest.h>

#include <string>

#include "error_message.h"
#include "temp_dir.h"

namespace {

using scene_test::error_of;
using scene_test::TempDir;

std::string error_reading(const TempDir& dir, const std::string& prototypes_yaml) {
  const auto file = dir.write("prototypes.yaml", prototypes_yaml);
  return error_of([&] { scene::load_prototype_library(file); });
}

TEST(PrototypeLibrary, ANonFiniteVertexIsRefusedWithItsLine) {
  TempDir dir;
  const std::string message = error_reading(
      dir, "prototypes:\n  - name: tip\n    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,.nan]]\n");
  EXPECT_EQ(message.rfind((dir.path() / "prototypes.yaml").string() + ":3:", 0), 0u) << message;
  EXPECT_NE(message.find("finite"), std::string::npos) << message;
  EXPECT_NE(error_reading(dir, "prototypes:\n  - name: tip\n    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,-.inf]]\n")
                .find("finite"),
            std::string::npos);
}

TEST(PrototypeLibrary, AnInfiniteWeightIsRefused) {
  TempDir dir;
  const std::string message = error_reading(
      dir, "prototypes:\n  - name: tet\n    weight: .inf\n    vertices: [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]\n");
  EXPECT_EQ(message.rfind((dir.path() / "prototypes.yaml").string() + ":3:", 0), 0u) << message;
  EXPECT_NE(message.find("weight must be a finite number"), std::string::npos) << message;
}

TEST(PrototypeLibrary, TooManyPointsAreRefusedBeforeTheHull) {
  TempDir dir;
  std::string yaml = "prototypes:\n  - name: blob\n    vertices: [";
  for (int i = 0; i < 5000; ++i) yaml += (i ? ", [" : "[") + std::to_string(i % 17) + "," + std::to_string(i % 13) + "," + std::to_string(i) + "]";
  yaml += "]\n";
  const std::string message = error_reading(dir, yaml);
  EXPECT_NE(message.find("vertices is a list of at most"), std::string::npos) << message;
}

}  // namespace
