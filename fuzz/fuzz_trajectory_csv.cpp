// The prescribed trajectory's CSV (scene::CsvTrajectory); an accepted one is also
// sampled across and beyond its time span.
#include "fuzz_support.h"
#include "scene/csv_trajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  fuzz::accept_or_refuse([&] {
    const scene::CsvTrajectory t = scene::CsvTrajectory::parse(fuzz::as_text(data, size), "fuzz.csv");
    const double t0 = t.start_time_s(), t1 = t.end_time_s();
    for (int i = -2; i <= 12; ++i) {
      const double time_s = t0 + (t1 - t0) * i / 10.0;
      (void)t.pose_at(time_s);
      (void)t.velocity_at(time_s);
    }
  });
  return 0;
}
