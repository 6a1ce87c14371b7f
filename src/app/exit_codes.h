// One mapping, for every command, of what the libraries throw to the documented exit
// codes (commands.h), with a one-line message on stderr that names the command: a bad
// command line (CLI11's ParseError, app/cli.h) -> 2; bad input (a scene, an asset,
// measured data, a record the analysis cannot use) -> 3; a simulation that blew up -> 4;
// output that cannot be written -> 5; anything else at run time (fonts, GL, out of
// memory, an unexpected exception) -> 1.
#pragma once

namespace app {

// The exit code of the exception being handled (call it inside a catch block only),
// after printing "bucketdem COMMAND: what" on stderr.
int report_current_exception(const char* command);

template <class Body>
int with_exit_codes(const char* command, Body&& body) {
  try {
    return body();
  } catch (...) {
    return report_current_exception(command);
  }
}

}  // namespace app
