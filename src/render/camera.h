// Camera presets and the view / projection matrices (OpenGL conventions, column-major).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/render_settings.h"

namespace render {

using Mat4f = Eigen::Matrix4f;

struct Bounds {
  dem::Vec3 min_m = dem::Vec3::Constant(1e30);
  dem::Vec3 max_m = dem::Vec3::Constant(-1e30);
  void add(const dem::Vec3& p) { min_m = min_m.cwiseMin(p); max_m = max_m.cwiseMax(p); }
  void add(const dem::Vec3& centre, double radius) {
    add(centre - dem::Vec3::Constant(radius));
    add(centre + dem::Vec3::Constant(radius));
  }
  bool empty() const { return (min_m.array() > max_m.array()).any(); }
  dem::Vec3 centre() const { return 0.5 * (min_m + max_m); }
  dem::Vec3 size() const { return max_m - min_m; }
};

Mat4f look_at(const dem::Vec3& eye, const dem::Vec3& target, const dem::Vec3& up);
Mat4f perspective(double vertical_fov_deg, double aspect, double near_m, double far_m);
Mat4f orthographic(double left, double right, double bottom, double top, double near_m, double far_m);

// a preset framed on the scene (or the tool, or settings.window_m); `free` returns settings.free_camera
Camera choose_camera(const RenderSettings& settings, const Bounds& scene, const Bounds& first_tool,
                     double aspect);

struct ViewMatrices {
  Mat4f view;
  Mat4f projection;
  double pixels_per_metre_at_target;  // for the scale bar
};

ViewMatrices view_matrices(const Camera& camera, const Bounds& scene, int viewport_width_px,
                           int viewport_height_px);

// light space of the directional light: ortho box around the scene's bounding sphere
Mat4f light_view_projection(const dem::Vec3& towards_light, const Bounds& scene);

}  // namespace render
