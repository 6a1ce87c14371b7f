// The 3-D part of a frame: shadow pass, instanced particles, tool meshes, floor,
// then the bin plates (transparent or outlined). GPU buffers are kept between frames.
#pragma once

#include <glad/gl.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/colouring.h"
#include "render/frame.h"
#include "render/render_settings.h"
#include "render/shader_program.h"
#include "render/triangle_mesh.h"

namespace render {

// one instance as the vertex shader reads it (solid.vert locations 2..5)
struct InstanceData {
  float position[3];     // m
  float orientation[4];  // quaternion x, y, z, w
  float scale;           // m per body unit
  float colour[3];
};

class GpuMesh {
 public:
  explicit GpuMesh(const TriangleMesh& mesh);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  void draw(const std::vector<InstanceData>& instances);
  const TriangleMesh& mesh() const { return mesh_; }

 private:
  TriangleMesh mesh_;
  GLuint vao_ = 0, vertex_buffer_ = 0, instance_buffer_ = 0;
};

class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // bounds of everything drawn but the floor (m); loads tool meshes as needed
  Bounds scene_bounds(const FrameScene& scene);
  Bounds tool_bounds(const FrameScene& scene, std::size_t tool);

  // draws into the bound framebuffer's current viewport
  void draw(const FrameScene& scene, const RenderSettings& settings, const ParticleColouring& colouring,
            const ViewMatrices& view, const Bounds& bounds);

 private:
  GpuMesh& tool_mesh(const std::string& path);
  void upload_prototypes(const FrameScene& scene);
  void draw_solids(const FrameScene& scene);  // particles and tools, with the bound program
  void ensure_shadow_map(int size_px);
  void draw_floor(const FrameScene& scene, const Bounds& bounds, const std::array<float, 4>& keep_all);
  void draw_bin_plates(const FrameScene& scene, const RenderSettings& settings, const Mat4f& view_projection,
                       const std::array<float, 4>& clip_plane);

  ShaderProgram solid_, shadow_, lines_;
  std::vector<std::unique_ptr<GpuMesh>> prototypes_;
  std::size_t prototype_hash_ = 0;
  std::map<std::string, std::unique_ptr<GpuMesh>> tools_;
  std::vector<std::vector<InstanceData>> instances_by_prototype_;
  GLuint shadow_fbo_ = 0, shadow_texture_ = 0;
  int shadow_size_px_ = 0;
  GLuint line_vao_ = 0, line_buffer_ = 0;
};

}  // namespace render
