// The message of the scene::InputError a call throws, for tests of error texts.
#pragma once

#include <string>

#include "scene/input_error.h"

namespace scene_test {

// "" if f throws no InputError
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const scene::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace scene_test
