// Files that appear whole or not at all: bytes go to a temporary file in the same
// folder, which is flushed to disk (fsync) and renamed over the target. A crash
// or an exception mid-way leaves the previous file (or none), never half a file.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string_view>

namespace scene {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes bytes to path atomically. Throws OutputError naming the path and the reason.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// Streaming variant for CSV/VTK/JSON writers:
//   AtomicFile out(path);
//   out.stream() << ...;
//   out.commit();  // the file appears now
// Destroyed without commit(), the temporary file is removed and the target left untouched.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(AtomicFile&&) noexcept;
  AtomicFile& operator=(AtomicFile&&) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  void write(std::string_view bytes) { stream() << bytes; }
  // Flushes, syncs, closes and renames over the target. Throws OutputError.
  void commit();
  bool committed() const;
  const std::filesystem::path& path() const;
  const std::filesystem::path& temporary_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scene
