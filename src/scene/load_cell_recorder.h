// The bucket's load cells: the soil's force on the bucket averaged over each sampling
// interval (0.01 s: 100 Hz, like the rig), with the pose, payload, contacts and the
// particles' kinetic energy at the end of the interval. Time 0 of the record is the
// first step with a particle touching the bucket (docs/run-output.md: forces.csv).
// Rows are plain data, so that the recorder is saved with a run's checkpoints.
#pragma once

#include <filesystem>
#include <vector>

#include "dem/state.h"
#include "scene/bucket_settings.h"
#include "scene/planar_pose.h"

namespace scene {

enum class RecordedPhase : int { push = 0, rotate_lift = 1, hold = 2, prescribed = 3 };
const char* recorded_phase_name(RecordedPhase phase);

struct LoadCellRow {
  double absolute_time_s = 0.0;  // since the start of the dig
  double fx_N = 0.0;             // positive resisting the push (against +x)
  double fz_N = 0.0;             // positive downward on the bucket
  double fy_N = 0.0;             // towards +y
  double x_m = 0.0, z_m = 0.0, pitch_deg = 0.0;
  double payload_kg = 0.0;
  double contacts = 0.0;
  double kinetic_energy_J = 0.0;
  RecordedPhase phase = RecordedPhase::push;
};

class LoadCellRecorder {
 public:
  struct Progress {  // plain data
    double start_time_s = 0.0;   // state time at the start of the dig
    double next_sample_s = 0.0;  // absolute dig time of the next row
    double interval_s = 0.01;
    double first_contact_s = -1.0;  // absolute dig time; < 0: no contact yet
    dem::Vec3 force_sum_N = dem::Vec3::Zero();
    double steps_in_sample = 0.0;
    double force_scale = 1.0;    // 2 in a half-domain run: the other half pushes too
  };

  LoadCellRecorder(double start_time_s, double interval_s, double force_scale);
  LoadCellRecorder(Progress progress, std::vector<LoadCellRow> rows) : p_(progress), rows_(std::move(rows)) {}

  // after every step; returns true when a row was added
  bool after_step(const dem::State& state, int bucket_body, const Bucket& bucket, const PlanarPose& pose,
                  RecordedPhase phase);

  // the horizontal force of the last row (what the operator reads off the load cell), N
  double last_horizontal_force_N() const { return rows_.empty() ? 0.0 : rows_.back().fx_N; }
  const std::vector<LoadCellRow>& rows() const { return rows_; }
  const Progress& progress() const { return p_; }
  double first_contact_s() const { return p_.first_contact_s; }

  // forces.csv (atomically); time_s is relative to the first contact (the absolute time
  // while there has been none)
  void save_csv(const std::filesystem::path& file) const;

 private:
  Progress p_;
  std::vector<LoadCellRow> rows_;
};

// particle-bucket contacts touching at the last step
int bucket_contacts(const dem::State& state, int bucket_body);

}  // namespace scene
