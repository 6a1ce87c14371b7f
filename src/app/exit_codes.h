// One mapping, for every command that runs scenes or reads data, of what the libraries
// throw to the documented exit codes (commands.h), with a message on stderr that names
// the command: bad input (a scene, an asset, measured data, a record the analysis cannot
// use) -> 3; a simulation that blew up -> 4; anything else at run time (output that
// cannot be written, fonts, images) -> 1.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

#include "analysis/validation_error.h"
#include "app/commands.h"
#include "dem/step.h"
#include "scene/input_error.h"

namespace app {

template <class Body>
int with_exit_codes(const char* command, Body&& body) {
  const auto fail = [command](int code, const std::string& what) {
    std::fprintf(stderr, "bucketdem %s: %s\n", command, what.c_str());
    return code;
  };
  try {
    return body();
  } catch (const scene::InputError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const analysis::ValidationError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const std::invalid_argument& e) {  // e.g. a record too short to compare
    return fail(kExitBadInput, e.what());
  } catch (const dem::SimulationError& e) {
    return fail(kExitSimulation, std::string("a simulation blew up: ") + e.what());
  } catch (const std::runtime_error& e) {
    return fail(kExitFailure, e.what());
  }
}

}  // namespace app
