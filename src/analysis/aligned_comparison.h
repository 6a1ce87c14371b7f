// A measurement and replicate simulations brought onto one time grid, ready for
// metrics, significance and diagnosis:
//   1. the measurement is preprocessed (spikes removed, time 0 at first contact
//      from its forces, noise level estimated) and its phases found on the whole
//      record (the phase baseline needs the leading second in the air);
//   2. each simulation is put on the measurement's clock: by the bucket's path when
//      both follow the same one (a prescribed path: analysis/path_alignment.h), else
//      re-zeroed by the same force-based contact detector when its record has the
//      leading second to run it on, so both sides define "time 0" alike (a run's own
//      time 0 is the first touch of a particle, which a load cell cannot see);
//   3. all are resampled onto a grid at the simulations' step, covering only the
//      times every record has (nothing is extrapolated);
//   4. the replicates form the scatter band (mean +- 2 std; one run: zero width).
//
// A series of K records of the rig (the same dig repeated, each on a pile of its own) is
// compared as one: each record preprocessed alone, records 2..K put on the first one's
// clock by the bucket's path, then averaged. Their mean strays from the replicates' mean
// by the chaos of K piles averaged, variance (1/K + 1/n) s^2 instead of (1 + 1/n) s^2, so
// the band, the weights and every sigma built on "one more pile" use that (measured_records):
// the systematic part of an effect stays whole while the piles' scatter falls as 1/sqrt(K).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "analysis/comparison.h"
#include "analysis/measured_data.h"
#include "analysis/phases.h"
#include "analysis/preprocessing.h"
#include "analysis/simulation_run.h"

namespace analysis {

struct AlignmentOptions {
  PreprocessOptions preprocess;
  PhaseOptions phases;
  bool realign_simulations = true;
  // align by the path when the overlaid paths differ by at most this (rms, m): the same
  // prescribed path sampled twice differs by interpolation only (sub-mm), while an
  // operator's path on another pile differs by cm
  bool align_by_path = true;
  double path_tolerance_m = 0.005;
  // the band holds the next realisation (pile) as often as +-band_sigmas hold a Gaussian
  // draw, allowing for the few replicates (comparison.h, BandKind::prediction)
  double band_sigmas = 2.0;
};

struct AlignedComparison {
  Record measured;                 // preprocessed, on the grid (the mean of the records of a series)
  std::size_t measured_records = 1;  // K: records averaged into `measured`, each on its own pile
  std::vector<Record> measured_series;  // of a series (K >= 2): each record, preprocessed, on the grid
  std::vector<Record> replicates;  // on the grid
  ScatterBand band;
  PhaseSegmentation phases;        // on the grid
  PerComponent noise_sigma_N{};
  PreprocessLog log;
  std::vector<std::string> notes;  // what the alignment did, for the report
  std::size_t spikes_removed = 0;  // samples the Hampel filter replaced (in all the records)
  std::size_t raw_samples = 0;     // samples x components the filter looked at (all records)
  // the share of samples the same filter (at the measurement's noise floor) replaces in
  // the replicate runs: a DEM record has sharp transients of its own (grain impacts),
  // which a Gaussian-noise rate would take for spikes
  double replicate_spike_rate = 0.0;
  // measured transient events that no replicate shows at that time and that are larger than
  // every random event of the replicates in any component (model_transients.h; of a series,
  // the lower median over its records); that size
  std::size_t spikes_beyond_model = 0;
  double largest_model_transient_N = 0.0;
  bool aligned_by_path = false;    // every replicate was put on the measured clock by its path
};

// A record of phases on other times: each target takes the label of the source
// sample at or just before it.
PhaseSegmentation phases_on_times(const PhaseSegmentation& source, std::span<const double> source_times_s,
                                  std::span<const double> target_times_s);

// A simulated record re-zeroed by the measurement's contact detector (unchanged
// when it lacks the leading window or never rises above the detector's level).
Record realign_simulation(const Record& simulated, const FirstContactOptions& options, std::string* note = nullptr);

// A simulated record on the clock of `measured` (preprocessed: time 0 at its first
// contact): shifted by the bucket's path when options.align_by_path and the paths
// overlay within options.path_tolerance_m, otherwise as realign_simulation does.
struct AlignedRun {
  Record record;
  bool by_path = false;
  std::string note;  // what was done, for the report
};
AlignedRun align_simulation(const Record& measured, const Record& simulated, const AlignmentOptions& options);

// The grid: multiples of step_s within every record's time range.
std::vector<double> common_grid(std::span<const Record* const> records, double step_s);

// Throws std::invalid_argument when the records share too little time.
AlignedComparison align_for_comparison(const MeasuredData& measured, std::span<const Record> simulations,
                                       const AlignmentOptions& options = {});
// A series of records (above); throws std::invalid_argument for none, or when a record
// lacks a force component that the first one has.
AlignedComparison align_for_comparison(std::span<const MeasuredData> series, std::span<const Record> simulations,
                                       const AlignmentOptions& options = {});

}  // namespace analysis
