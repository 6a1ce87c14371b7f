// bucketdem synthesize: load-cell style data from a truth simulation run with
// hidden instrumental effects; writes M.csv, M.meta.yaml (synthetic: true) and
// M.truth.json (the hidden effects, for tests; the analysis never reads it).
#include <cstdio>
#include <filesystem>
#include <string>

#include "analysis/measured_csv.h"
#include "analysis/measured_metadata.h"
#include "analysis/synthesis.h"
#include "app/analysis_command_support.h"
#include "app/commands.h"
#include "app/options.h"
#include "scene/atomic_file.h"

namespace app {
namespace {

constexpr const char* kHelp = R"(usage: bucketdem synthesize --from RUN_DIR --out M.csv [--effect NAME=VALUE ...]
                            [--noise-N S] [--spikes K] [--spike-amplitude-N A] [--seed N]

Makes a measured-format record from a "truth" simulation run, as a rig would have
recorded it: the run's forces and trajectory with the hidden effects, white sensor
noise and spikes, on a clock that starts with the record (at least 1.5 s of the
bucket in the air before contact). Writes M.csv, M.meta.yaml (synthetic: true; the
truth pile's height, slope and bulk unit weight, as a lab would measure them) and
M.truth.json (the hidden effects and seeds).

  --from RUN_DIR        the truth run (`bucketdem run` output: forces.csv, run.json)
  --out M.csv           the record to write (its .meta.yaml and .truth.json beside it)
  --effect NAME=VALUE   a catalogue effect (repeatable; docs/analysis.md):
                          sensor_offset=N (all components) or sensor_offset.fx=N,
                          sensor_offset.fz=N, sensor_offset.fy=N;  sensor_gain=F;
                          time_lag=S (forces delayed against the trajectory);
                          spikes=K (K spikes).
                        Physical effects (particle_size, interface_friction,
                        rolling_resistance, density, bucket_geometry, bin_width) are
                        not applied here: make the truth run with them
                        (`bucketdem run SCENE --set KEY=VALUE`) and name them here too;
                        the run's run.json must show that override.
  --noise-N S           white noise on every force component, N (default 0.5)
  --spikes K            K spikes in addition to any spikes=K effect (default 0)
  --spike-amplitude-N A each spike's size is uniform in [0.5, 1] x A (default 60)
  --seed N              seed of the noise and the spikes (default 1)

Exit codes: 0 written, 2 bad command line (e.g. an unknown effect or a value out
of its range), 3 bad input run (the message names the file, row and column).
)";

}  // namespace

int synthesize_command(const Args& raw) {
  Args args = raw;
  const std::vector<std::string> effect_texts = take_repeated(args, "--effect");
  Options o(args, kHelp);
  if (o.help()) return kExitOk;
  const std::string from = o.text("--from", "");
  const std::string out = o.text("--out", "");
  const std::string noise_text = o.text("--noise-N", "0.5");
  const long long spikes = o.integer("--spikes", 0, 0, 100000);
  const std::string amplitude_text = o.text("--spike-amplitude-N", "60");
  const long long seed = o.integer("--seed", 1, 0, (1LL << 62));
  if (!o.finish()) return kExitUsage;
  if (from.empty() || out.empty())
    return std::fprintf(stderr, "bucketdem: synthesize needs --from RUN_DIR and --out M.csv\n"), kExitUsage;
  analysis::SynthesisOptions options;
  double noise = 0.0;
  if (!parse_number("--noise-N", noise_text, noise) || !parse_number("--spike-amplitude-N", amplitude_text, options.spike_amplitude_N))
    return kExitUsage;
  if (noise < 0.0 || options.spike_amplitude_N < 0.0)
    return std::fprintf(stderr, "bucketdem: --noise-N and --spike-amplitude-N must be >= 0\n"), kExitUsage;
  options.noise_sigma_N = {noise, noise, noise};
  options.spikes = static_cast<std::size_t>(spikes);
  options.seed = static_cast<std::uint64_t>(seed);
  try {
    for (const std::string& t : effect_texts) options.effects.push_back(analysis::parse_effect_assignment(t));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "bucketdem: %s\n", e.what());
    return kExitUsage;
  }
  try {
    const analysis::SimulationRun truth = analysis::load_run(from);
    const analysis::SyntheticMeasurement m = analysis::synthesize(truth, options);
    const std::filesystem::path csv = out;
    if (csv.has_parent_path()) std::filesystem::create_directories(csv.parent_path());
    analysis::write_measured_csv(csv, m.record);
    analysis::write_measured_metadata(analysis::metadata_path_for(csv), m.metadata);
    scene::write_file_atomically(analysis::truth_path_for(csv), m.truth.dump(2) + "\n");
    std::printf("synthesize: %s (%zu samples at %g Hz), %s, %s\n", csv.string().c_str(), m.record.size(),
                m.metadata.sampling_rate_Hz, analysis::metadata_path_for(csv).string().c_str(),
                analysis::truth_path_for(csv).string().c_str());
    return kExitOk;
  } catch (const analysis::ValidationError& e) {
    std::fprintf(stderr, "bucketdem: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "bucketdem: %s\n", e.what());
    return kExitBadInput;
  } catch (const scene::OutputError& e) {
    std::fprintf(stderr, "bucketdem: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace app
