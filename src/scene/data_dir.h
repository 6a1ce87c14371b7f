#pragma once
// Where bucketdem's read-only data (assets/, scenes/, shaders/) lives: BUCKETDEM_DATA_DIR if set;
// else <exe>/../share/bucketdem when it holds assets/ (an installed binary); else the source tree
// the binary was built from (the build-tree binary and the tests).
#include <filesystem>

namespace scene {

std::filesystem::path data_dir();

// data_dir() / "assets"
std::filesystem::path asset_dir();

}  // namespace scene
