#include "app/dig_window.h"

#include <algorithm>
#include <cmath>

namespace app {

render::ViewWindow dig_window_m(const scene::BinBodies& bin, double pile_height_m,
                                const dem::ConvexPolyhedron& bucket_hull, const scene::PlanarPose& start) {
  const dem::Pose pose = start.to_pose();
  const std::vector<dem::Vec3>& vertices = bucket_hull.vertices();
  double bucket_min_x_m = 1e300, bucket_max_z_m = -1e300, extent_m = 0.0;
  for (const dem::Vec3& v : vertices) {
    const dem::Vec3 w = pose.to_world(v);
    bucket_min_x_m = std::min(bucket_min_x_m, w.x());
    bucket_max_z_m = std::max(bucket_max_z_m, w.z());
    // the largest x-z distance between two vertices: the bucket's height in any pitch
    for (const dem::Vec3& u : vertices) extent_m = std::max(extent_m, std::hypot(u.x() - v.x(), u.z() - v.z()));
  }
  const double plate_m = bin.settings.plate_thickness_m;
  render::ViewWindow w;
  w.x_min_m = std::min(bucket_min_x_m, bin.box_min_x_m);
  w.x_max_m = bin.box_max_x_m + plate_m;
  w.z_min_m = bin.floor_z_m - plate_m;
  w.z_max_m = std::max(bin.floor_z_m + pile_height_m + extent_m, bucket_max_z_m);
  return w;
}

RenderOutputSettings with_dig_window(RenderOutputSettings settings, const RunSettings& run,
                                     const scene::PlanarPose& start) {
  if (settings.view.camera == render::CameraPreset::window && !settings.view.window_m)
    settings.view.window_m = dig_window_m(run.pile.bin, run.pile.pile.height_m, run.bucket.hull, start);
  return settings;
}

}  // namespace app
