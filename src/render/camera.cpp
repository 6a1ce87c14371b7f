#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace render {

Mat4f look_at(const dem::Vec3& eye, const dem::Vec3& target, const dem::Vec3& up) {
  const Eigen::Vector3f f = (target - eye).normalized().cast<float>();
  const Eigen::Vector3f s = f.cross(up.cast<float>()).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Mat4f m = Mat4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  const Eigen::Vector3f e = eye.cast<float>();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Mat4f perspective(double vertical_fov_deg, double aspect, double near_m, double far_m) {
  const double f = 1.0 / std::tan(0.5 * vertical_fov_deg * std::numbers::pi / 180.0);
  Mat4f m = Mat4f::Zero();
  m(0, 0) = float(f / aspect);
  m(1, 1) = float(f);
  m(2, 2) = float((far_m + near_m) / (near_m - far_m));
  m(2, 3) = float(2.0 * far_m * near_m / (near_m - far_m));
  m(3, 2) = -1.0f;
  return m;
}

Mat4f orthographic(double left, double right, double bottom, double top, double near_m, double far_m) {
  Mat4f m = Mat4f::Identity();
  m(0, 0) = float(2.0 / (right - left));
  m(1, 1) = float(2.0 / (top - bottom));
  m(2, 2) = float(-2.0 / (far_m - near_m));
  m(0, 3) = float(-(right + left) / (right - left));
  m(1, 3) = float(-(top + bottom) / (top - bottom));
  m(2, 3) = float(-(far_m + near_m) / (far_m - near_m));
  return m;
}

namespace {

// Side view from -y, x to the right, z up, looking 2 degrees down: exactly horizontal,
// every horizontal face (floor, bucket bottom) would project to zero area and flicker
// between frames and drivers; 2 degrees keeps them thin but stable (scale error 0.06 %).
constexpr double kSideElevationRad = 2.0 * std::numbers::pi / 180.0;

dem::Vec3 side_eye(const dem::Vec3& target, double distance_m) {
  return target + distance_m * dem::Vec3(0.0, -std::cos(kSideElevationRad), std::sin(kSideElevationRad));
}

Camera side_camera(const Bounds& b, double aspect, double margin) {
  Camera c;
  const dem::Vec3 centre = b.centre();
  const dem::Vec3 size = b.size();
  c.orthographic = true;
  c.ortho_height_m = std::max(size.z(), size.x() / aspect) * (1.0 + 2.0 * margin);
  c.target_m = centre;
  c.eye_m = side_eye(centre, size.y() + 1.0);
  return c;
}

// the side view of a rectangle of the x-z plane; y (the eye's distance) from the scene
Camera window_camera(const ViewWindow& w, const Bounds& scene, double aspect, double margin) {
  Bounds b;
  b.add(dem::Vec3(w.x_min_m, scene.min_m.y(), w.z_min_m));
  b.add(dem::Vec3(w.x_max_m, scene.max_m.y(), w.z_max_m));
  return side_camera(b, aspect, margin);
}

}  // namespace

Camera choose_camera(const RenderSettings& settings, const Bounds& scene, const Bounds& first_tool,
                     double aspect) {
  const Bounds b = scene.empty() ? Bounds{dem::Vec3::Constant(-0.5), dem::Vec3::Constant(0.5)} : scene;
  switch (settings.camera) {
    case CameraPreset::side: return side_camera(b, aspect, settings.view_margin);
    case CameraPreset::follow_tool: {
      if (first_tool.empty()) return side_camera(b, aspect, settings.view_margin);
      // the tool and the soil around it: three tool sizes, at least 0.3 m high
      Camera c = side_camera(b, aspect, settings.view_margin);
      const double tool_extent = std::max(first_tool.size().x() / aspect, first_tool.size().z());
      c.ortho_height_m = std::max(0.3, 3.0 * tool_extent);
      c.target_m = first_tool.centre();
      c.eye_m = side_eye(c.target_m, b.size().y() + 1.0);
      return c;
    }
    case CameraPreset::window:
      if (!settings.window_m) return side_camera(b, aspect, settings.view_margin);
      return window_camera(*settings.window_m, b, aspect, settings.view_margin);
    case CameraPreset::three_quarter: {
      Camera c;
      const double radius = 0.5 * b.size().norm();
      c.vertical_fov_deg = 30.0;
      const double fit = radius * (1.0 + settings.view_margin) /
                         std::sin(0.5 * c.vertical_fov_deg * std::numbers::pi / 180.0) /
                         std::min(1.0, aspect);
      c.target_m = b.centre();
      c.eye_m = c.target_m + fit * dem::Vec3(-0.55, -0.75, 0.45).normalized();
      return c;
    }
    case CameraPreset::free: break;
  }
  return settings.free_camera;
}

ViewMatrices view_matrices(const Camera& camera, const Bounds& scene, int viewport_width_px,
                           int viewport_height_px) {
  const double aspect = double(viewport_width_px) / viewport_height_px;
  ViewMatrices v;
  v.view = look_at(camera.eye_m, camera.target_m, camera.up);
  // depth range from the scene's bounding sphere seen from the eye
  const double distance = (camera.target_m - camera.eye_m).norm();
  const double radius = scene.empty() ? 1.0 : 0.5 * scene.size().norm() + (scene.centre() - camera.target_m).norm();
  const double far_m = distance + radius + 0.1;
  if (camera.orthographic) {
    const double h = 0.5 * camera.ortho_height_m, w = h * aspect;
    v.projection = orthographic(-w, w, -h, h, std::max(1e-3, distance - radius - 0.1), far_m);
    v.pixels_per_metre_at_target = viewport_height_px / camera.ortho_height_m;
  } else {
    const double near_m = std::max(0.01, distance - radius - 0.1);
    v.projection = perspective(camera.vertical_fov_deg, aspect, near_m, far_m);
    v.pixels_per_metre_at_target =
        viewport_height_px / (2.0 * distance * std::tan(0.5 * camera.vertical_fov_deg * std::numbers::pi / 180.0));
  }
  return v;
}

Mat4f light_view_projection(const dem::Vec3& towards_light, const Bounds& scene) {
  const dem::Vec3 centre = scene.centre();
  const double radius = std::max(1e-3, 0.5 * scene.size().norm());
  const dem::Vec3 dir = towards_light.normalized();
  const dem::Vec3 up = std::abs(dir.z()) > 0.99 ? dem::Vec3(0, 1, 0) : dem::Vec3(0, 0, 1);
  const Mat4f view = look_at(centre + dir * (2.0 * radius), centre, up);
  return orthographic(-radius, radius, -radius, radius, radius * 0.5, radius * 3.5) * view;
}

}  // namespace render
