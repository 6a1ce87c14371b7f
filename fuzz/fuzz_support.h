// What every fuzz target shares: a reader may accept its input or refuse it with an
// input error (the program's exit 3, app/exit_codes.cpp); anything else it throws is a
// bug and aborts, so that libFuzzer keeps the input. Readers that take a path get the
// input through a file in a folder of this process's own.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "analysis/validation_error.h"
#include "render/png_io.h"
#include "scene/input_error.h"

namespace fuzz {

// runs body; returns normally when it succeeds or refuses the input as the program would
template <class Body>
void accept_or_refuse(Body&& body) {
  try {
    body();
  } catch (const scene::InputError&) {
  } catch (const analysis::ValidationError&) {
  } catch (const render::ImageFileError&) {
  } catch (const std::invalid_argument&) {  // dem::GeometryError among them
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not an input error: %s\n", e.what());
    std::abort();
  }
}

// a folder of this process's own for the input files
inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("bucketdem-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path write_input(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

inline std::string_view as_text(const unsigned char* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace fuzz
