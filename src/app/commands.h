// Subcommands of the bucketdem executable. Each takes the arguments after its
// name and returns the process exit code (see README: exit codes).
#pragma once

#include <string>
#include <vector>

namespace app {

using Args = std::vector<std::string>;

// exit codes shared by all subcommands
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // the command ran and found a failure (e.g. images differ)
inline constexpr int kExitUsage = 2;       // bad command line
inline constexpr int kExitBadInput = 3;    // invalid scene, asset or data file
inline constexpr int kExitSimulation = 4;  // the simulation blew up
inline constexpr int kExitOutput = 5;      // an output file or folder cannot be written

int bench_command(const Args& args);
int run_command(const Args& args);     // run_command.cpp
int calibrate_repose_command(const Args& args);  // calibrate_repose_command.cpp
int imgdiff_command(const Args& args);  // imgdiff_command.cpp
int render_command(const Args& args);   // render_command.cpp
int compare_command(const Args& args);     // compare_command.cpp
int synthesize_command(const Args& args);  // synthesize_command.cpp
int diagnose_command(const Args& args);    // diagnose_command.cpp
int diagnose_campaign_command(const Args& args);  // diagnose_campaign_command.cpp
int campaign_command(const Args& args);    // campaign_command.cpp
int keys_command(const Args& args);        // keys_command.cpp
int shear_command(const Args& args);       // shear_command.cpp
int step_check_command(const Args& args);  // step_check_command.cpp

}  // namespace app
