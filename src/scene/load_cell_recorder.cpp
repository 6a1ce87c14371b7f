#include "scene/load_cell_recorder.h"

#include <numbers>

#include "scene/csv_writer.h"

namespace scene {

const char* recorded_phase_name(RecordedPhase phase) {
  switch (phase) {
    case RecordedPhase::push: return "push";
    case RecordedPhase::rotate_lift: return "rotate_lift";
    case RecordedPhase::hold: return "hold";
    case RecordedPhase::prescribed: return "csv";
  }
  return "?";
}

int bucket_contacts(const dem::State& state, int bucket_body) {
  int n = 0;
  const auto& pairs = state.neighbours.part_pairs;
  for (size_t k = 0; k < pairs.size() && k < state.work.part_contact.size(); ++k)
    if (pairs[k].body == bucket_body && state.work.part_contact[k].touching) ++n;
  return n;
}

LoadCellRecorder::LoadCellRecorder(double start_time_s, double interval_s, double force_scale) {
  p_.start_time_s = start_time_s;
  p_.interval_s = interval_s;
  p_.next_sample_s = interval_s;
  p_.force_scale = force_scale;
}

bool LoadCellRecorder::after_step(const dem::State& state, int bucket_body, const Bucket& bucket,
                                  const PlanarPose& pose, RecordedPhase phase) {
  const double t = state.time_s - p_.start_time_s;
  const dem::BodyState& body = state.bodies[static_cast<size_t>(bucket_body)];
  p_.force_sum_N += body.force_N;
  p_.steps_in_sample += 1.0;
  if (p_.first_contact_s < 0.0 && bucket_contacts(state, bucket_body) > 0) p_.first_contact_s = t;
  if (t + 1e-9 < p_.next_sample_s) return false;
  const dem::Vec3 mean_N = p_.force_scale * p_.force_sum_N / p_.steps_in_sample;
  LoadCellRow r;
  r.absolute_time_s = p_.next_sample_s;
  // + 0.0 turns a negated zero into +0 (a "-0" in the CSV would only puzzle)
  r.fx_N = -mean_N.x() + 0.0;
  r.fz_N = -mean_N.z() + 0.0;
  r.fy_N = p_.force_scale == 1.0 ? mean_N.y() + 0.0 : 0.0;  // a half-domain's lateral forces cancel by symmetry
  r.x_m = pose.x_m;
  r.z_m = pose.z_m;
  r.pitch_deg = pose.pitch_rad * 180.0 / std::numbers::pi;
  r.payload_kg = p_.force_scale * payload_mass_kg(bucket, body.pose, state);
  r.contacts = bucket_contacts(state, bucket_body);
  double energy_J = 0.0;
  const dem::Particles& p = state.particles;
  for (size_t i = 0; i < p.size(); ++i) {
    const dem::Vec3 l_body = p.orientation[i].conjugate() * p.angular_momentum_kg_m2_s[i];
    energy_J += 0.5 * p.mass_kg[i] * p.velocity_m_s[i].squaredNorm() +
                0.5 * (l_body.array().square() / p.inertia_kg_m2[i].array()).sum();
  }
  r.kinetic_energy_J = p_.force_scale * energy_J;
  r.phase = phase;
  rows_.push_back(r);
  p_.force_sum_N.setZero();
  p_.steps_in_sample = 0.0;
  p_.next_sample_s += p_.interval_s;
  return true;
}

void LoadCellRecorder::save_csv(const std::filesystem::path& file) const {
  CsvWriter csv(file,
                {"time_s", "fx_N", "fz_N", "fy_N", "x_m", "z_m", "pitch_deg", "absolute_time_s", "payload_kg",
                 "contacts", "kinetic_energy_J", "phase"});
  const double zero_s = p_.first_contact_s >= 0.0 ? p_.first_contact_s : 0.0;
  for (const LoadCellRow& r : rows_)
    csv.row({r.absolute_time_s - zero_s, r.fx_N, r.fz_N, r.fy_N, r.x_m, r.z_m, r.pitch_deg, r.absolute_time_s,
             r.payload_kg, r.contacts, r.kinetic_energy_J, static_cast<double>(r.phase)});
  csv.save();
}

}  // namespace scene
