// How to draw a FrameScene: size, camera, colouring, overlays. Defaults give the
// paper's Figure-10 side view with time stamp and scale bar.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "dem/types.h"
#include "render/gl_context.h"

namespace render {

enum class CameraPreset {
  side,           // along the lateral axis (y), orthographic, the whole scene
  three_quarter,  // perspective from the front-left, above
  follow_tool,    // side view centred on the first tool
  window,         // side view of RenderSettings::window_m, the same whatever the frame shows
  free            // RenderSettings::free_camera
};

// a rectangle of the side view's x-z plane (m): what the `window` preset frames
struct ViewWindow {
  double x_min_m = 0.0, x_max_m = 0.0;
  double z_min_m = 0.0, z_max_m = 0.0;
};

struct Camera {
  dem::Vec3 eye_m = {0.0, -2.0, 0.5};
  dem::Vec3 target_m = {0.0, 0.0, 0.2};
  dem::Vec3 up = {0.0, 0.0, 1.0};
  double vertical_fov_deg = 30.0;  // perspective
  bool orthographic = false;
  double ortho_height_m = 0.8;     // visible height when orthographic
};

enum class ColourBy {
  shape,    // one colour per prototype, legend of names
  height,   // z of the centroid, colour bar in m
  speed,    // |v|, colour bar in m/s
  palette   // gravel tones, varied per particle (no legend)
};

enum class PlateStyle { transparent, outline, hidden };
enum class PlotPlacement { none, bottom, right };

struct RenderSettings {
  int width_px = 1280;
  int height_px = 720;

  CameraPreset camera = CameraPreset::side;
  Camera free_camera;                     // used when camera == free
  // used when camera == window: a fixed frame, so that a video or a montage does not move
  // with what the scene holds (app/dig_window.h: the dig's region); absent: as side
  std::optional<ViewWindow> window_m;
  double view_margin = 0.08;              // presets: empty border around the scene, fraction

  ColourBy colour_by = ColourBy::shape;
  std::optional<std::array<double, 2>> colour_range;  // m or m/s; from the data if absent
  PlateStyle plates = PlateStyle::transparent;
  // cutaway: only what lies at y >= section_y_m is drawn (behind the plane as the side
  // presets see it from -y): particles whose centroid lies there (whole polyhedra), tool
  // meshes and plates clipped at the plane. With 0 (the bucket's centre line) the side view
  // shows the pile's and the bucket's section, the load inside the bucket included.
  // Absent: everything is drawn.
  std::optional<double> section_y_m;

  // skip particles an orthographic view surely cannot see (render/occlusion_cull.h): the same
  // pixels, a fraction of the triangles; off only to check that claim
  bool occlusion_culling = true;
  int msaa_samples = 4;                   // antialiasing: stable images under sub-pixel changes
  bool shadows = true;
  int shadow_map_px = 2048;

  PlotPlacement plot = PlotPlacement::none;
  double plot_fraction = 0.32;            // share of the image height (bottom) or width (right)
  bool time_stamp = true;
  bool scale_bar = true;                  // orthographic views: a round length, labelled in m
  bool legend = true;                     // when colour encodes a value or a shape

  std::string font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  GlBackend backend = GlBackend::automatic;
};

}  // namespace render
