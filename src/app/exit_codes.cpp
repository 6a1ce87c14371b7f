#include "app/exit_codes.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>

#include "analysis/validation_error.h"
#include "app/commands.h"
#include "app/executor_runs.h"
#include "dem/step.h"
#include "render/png_io.h"
#include "scene/atomic_file.h"
#include "scene/input_error.h"

namespace app {
namespace {

int fail(const char* command, int code, const std::string& what) {
  std::fprintf(stderr, "bucketdem %s: %s\n", command, what.c_str());
  return code;
}

}  // namespace

int report_current_exception(const char* command) {
  try {
    throw;
  } catch (const CLI::ParseError& e) {  // app/cli.h: the command line
    return fail(command, kExitUsage, e.what());
  } catch (const RunsInterrupted&) {
    return fail(command, kExitFailure, "interrupted (Ctrl-C): the runs finished so far are kept, and the same command "
                                       "goes on from them");
  } catch (const scene::OutputError& e) {
    return fail(command, kExitOutput, e.what());
  } catch (const render::ImageWriteError& e) {
    return fail(command, kExitOutput, e.what());
  } catch (const scene::InputError& e) {
    return fail(command, kExitBadInput, e.what());
  } catch (const analysis::ValidationError& e) {
    return fail(command, kExitBadInput, e.what());
  } catch (const render::ImageFileError& e) {
    return fail(command, kExitBadInput, e.what());
  } catch (const std::invalid_argument& e) {  // e.g. a record too short to compare
    return fail(command, kExitBadInput, e.what());
  } catch (const dem::SimulationError& e) {
    return fail(command, kExitSimulation, std::string("a simulation blew up: ") + e.what());
  } catch (const std::bad_alloc&) {
    return fail(command, kExitFailure, "out of memory");
  } catch (const std::exception& e) {
    return fail(command, kExitFailure, e.what());
  } catch (...) {
    return fail(command, kExitFailure, "an unexpected error (not a std::exception)");
  }
}

}  // namespace app
