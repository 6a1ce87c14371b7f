// bucketdem: command-line entry point; dispatches to the subcommands.
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

#include "app/calibrate_command.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/wait_policy.h"
#include "scene/data_dir.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  std::function<int(const app::Args&)> run;
};

const Command kCommands[] = {
    {"run", "run a scene: pile, dig, load-cell record (docs/run-output.md)", app::run_command},
    {"campaign", "run a list of scenes on this machine or a Slurm cluster (docs/campaigns.md)", app::campaign_command},
    {"calibrate-repose", "find the friction angle that gives the pile a target slope", app::calibrate_repose_command},
    {"shear", "a DEM shear test of a scene's grains: phi and the bucket friction delta (docs/shear-test.md)",
     app::shear_command},
    {"step-check", "is a scene's time step stable on its settled pile? (docs/engine.md, \"Time step\")",
     app::step_check_command},
    {"bench", "time the engine on a settled bed of N particles", app::bench_command},
    {"render", "draw a run again from its saved snapshots: PNGs, montage, video (no simulation)", app::render_command},
    {"imgdiff", "compare two rendered PNGs (jitter-tolerant); exit 1 if they differ", app::imgdiff_command},
    {"compare", "a measured record against simulation runs: metrics, scatter band, report", app::compare_command},
    {"synthesize", "measured-format data from a run with hidden instrumental effects", app::synthesize_command},
    {"diagnose", "name the cause of a disagreement from the effect catalogue", app::diagnose_command},
    {"diagnose-campaign", "diagnose records of several series together: shared physical effects",
     app::diagnose_campaign_command},
    {"calibrate", "fit physical parameters to measured records by re-simulation (NLopt)", app::calibrate_command},
    {"keys", "list the keys a scene may set: type, default, range, unit, meaning (markdown)", app::keys_command},
};

void print_help() {
  std::printf("bucketdem %s - DEM simulation of a loader bucket digging a gravel pile\n\n", BUCKETDEM_VERSION);
  std::printf("usage: bucketdem COMMAND [options]   (bucketdem COMMAND --help for details)\n\ncommands:\n");
  for (const Command& c : kCommands) std::printf("  %-18s %s\n", c.name, c.summary);
  std::printf(
      "\nexit codes, every command: 0 ok; 2 bad command line; 3 bad input file (scene, asset,\n"
      "measured data, checkpoint, PNG); 4 a simulation blew up; 5 an output file or folder cannot\n"
      "be written; 1 an unexpected error (out of memory, GL, fonts) and besides:\n"
      "  imgdiff             1 the images differ\n"
      "  calibrate-repose    1 no friction angle gave the target slope within the tolerance\n");
}

}  // namespace

int main(int argc, char** argv) {
  app::ensure_wait_policy(argv);
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    print_help();
    return argc < 2 ? app::kExitUsage : app::kExitOk;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("bucketdem %s\ndata: %s\n", BUCKETDEM_VERSION, scene::data_dir().c_str());
    return app::kExitOk;
  }
  const app::Args args(argv + 2, argv + argc);
  for (const Command& c : kCommands)
    if (argv[1] == std::string(c.name)) return app::with_exit_codes(c.name, [&] { return c.run(args); });
  std::fprintf(stderr, "bucketdem: unknown command '%s' (try bucketdem --help)\n", argv[1]);
  return app::kExitUsage;
}
