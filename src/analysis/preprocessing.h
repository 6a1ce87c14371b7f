// Preprocessing of a validated measured record, each step logged:
//   1. spike removal (Hampel filter) on every force component,
//   2. time 0 at first contact (found from the despiked forces),
//   3. optional resampling onto given times (e.g. the simulation's), in the
//      shifted clock, keeping only the targets that the record covers.
// Spikes go first so that a spike in the approach cannot pass for contact.
// The forces are not tared: a pre-contact offset is evidence for the
// `sensor_offset` candidate and must reach the diagnosis.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "analysis/first_contact.h"
#include "analysis/hampel_filter.h"
#include "analysis/record.h"

namespace analysis {

struct PreprocessStep {
  std::string name;         // "spike removal", "time zero at first contact", "resampling"
  std::string description;  // what was done, with numbers
  std::size_t samples_affected = 0;
};

struct PreprocessLog {
  std::vector<PreprocessStep> steps;
  std::string to_string() const;  // one line per step
};

struct PreprocessOptions {
  bool remove_spikes = true;
  HampelOptions hampel;
  bool shift_time_to_contact = true;
  FirstContactOptions contact;
};

struct PreprocessResult {
  Record record;
  PreprocessLog log;
  std::optional<FirstContact> contact;  // in the original clock
  PerComponent noise_sigma_N{};         // white-noise level per component (first differences, after despiking)
};

// target_times_s: resample onto these (in the shifted clock) when given.
PreprocessResult preprocess(const Record& record, const PreprocessOptions& options = {},
                            std::optional<std::span<const double>> target_times_s = std::nullopt);

}  // namespace analysis
