#include "scene/atomic_file.h"

#include <gtest/gtest.h>

#include <string>

#include "temp_dir.h"

namespace {

using scene_test::read_text;
using scene_test::TempDir;

size_t files_in(const std::filesystem::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporaryFile) {
  TempDir dir;
  const auto path = dir.path() / "run.json";
  scene::write_file_atomically(path, "first");
  EXPECT_EQ(read_text(path), "first");
  scene::write_file_atomically(path, "second, longer");
  EXPECT_EQ(read_text(path), "second, longer");
  EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(AtomicFile, StreamIsInvisibleUntilCommit) {
  TempDir dir;
  const auto path = dir.path() / "forces.csv";
  scene::AtomicFile out(path);
  std::string expected;
  for (int i = 0; i < 100000; ++i) {  // well past the stream's buffer
    const std::string row = std::to_string(i) + "," + std::to_string(i * 0.5) + "\n";
    out.stream() << row;
    expected += row;
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  out.commit();
  EXPECT_TRUE(out.committed());
  EXPECT_EQ(read_text(path), expected);
  EXPECT_FALSE(std::filesystem::exists(out.temporary_path()));
  EXPECT_THROW(out.stream(), scene::OutputError);
}

TEST(AtomicFile, AbandonedFileKeepsThePreviousContent) {
  TempDir dir;
  const auto path = dir.path() / "state.bin";
  scene::write_file_atomically(path, "good");
  {
    scene::AtomicFile out(path);
    out.write("half a fi");
  }  // destroyed without commit, as when an exception unwinds
  EXPECT_EQ(read_text(path), "good");
  EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(AtomicFile, MissingFolderIsAnError) {
  TempDir dir;
  try {
    scene::write_file_atomically(dir.path() / "no" / "such" / "x.csv", "x");
    FAIL() << "expected OutputError";
  } catch (const scene::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
