// Checks of a parsed measured CSV across rows: time order, duplicated rows,
// gaps, the sampling rate against the metadata, and values whose size says the
// unit in the header is wrong. The thresholds are those of a 1/12-scale bucket
// rig (docs/measured-data.md explains each one).
#pragma once

#include <numbers>

#include "analysis/measured_csv.h"
#include "analysis/measured_metadata.h"
#include "analysis/validation_error.h"

namespace analysis {

struct RecordCheckOptions {
  double gap_factor = 1.5;                  // a step longer than this x nominal is a gap
  double sampling_rate_tolerance = 0.10;    // relative difference from the metadata's rate
  // |F| of a 1/12-scale bucket stays below about 2 kN (the rig's horizontal
  // capacity is about 200 N); a record whose largest |F| is below 2 N has no dig in it
  // at the declared unit, most likely kN written as N
  double max_plausible_force_N = 2000.0;
  double min_plausible_peak_force_N = 2.0;
  // the bin is a few metres long: larger positions are mm written as m; a
  // declared-mm trajectory that moves less than 5 mm is m written as mm
  double max_plausible_position_m = 5.0;
  double min_plausible_motion_m = 0.005;
  // a dig rotates the bucket by tens of degrees: a "deg" pitch that stays within
  // +-2 pi yet moves by more than 0.35 (20 deg if those were radians) is radians;
  // a "rad" pitch beyond +-2 pi is degrees
  bool check_pitch_units = true;
  double min_radian_like_pitch_range = 0.35;
};

// Adds an issue per problem to `issues`; metadata may be null (then the nominal
// step is the median step and the rate is not compared).
void check_measured_record(const MeasuredCsv& csv, const MeasuredMetadata* metadata, IssueList& issues,
                           const RecordCheckOptions& options = {});

}  // namespace analysis
