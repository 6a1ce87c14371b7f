// Raw bytes of plain-data values, for checkpoints and a run's progress: read back on
// the same kind of machine (the files' version fields guard format changes).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "scene/input_error.h"

namespace scene {

struct BinaryWriter {
  std::string out;
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_standard_layout_v<T>);  // Eigen fixed-size types too
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) pod(x);
  }
  void text(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out += s;
  }
};

struct BinaryReader {
  const std::string& in;
  size_t at = 0;
  std::string file;  // named in errors
  template <class T>
  void pod(T& v) {
    static_assert(std::is_standard_layout_v<T>);
    if (at + sizeof v > in.size()) throw InputError(file + ": file is truncated");
    std::memcpy(static_cast<void*>(&v), in.data() + at, sizeof v);
    at += sizeof v;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    if (n > (in.size() - at) / sizeof(T)) throw InputError(file + ": file is truncated");
    v.resize(n);
    for (T& x : v) pod(x);
  }
  void text(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    if (n > in.size() - at) throw InputError(file + ": file is truncated");
    s.assign(in, at, n);
    at += n;
  }
};

}  // namespace scene
