#include "render/scene_renderer.h"

#include "render/occlusion_cull.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>

namespace render {

namespace {

// light from above, front (-y) and right (+x): shadows fall back-left, visible from the presets
const dem::Vec3 kTowardsLight = dem::Vec3(0.55, -0.5, 1.0).normalized();
const Rgb kFloorColour = {0.78f, 0.76f, 0.72f};
const Rgb kPlateColour = {0.55f, 0.70f, 0.85f};
constexpr float kPlateAlpha = 0.10f;

InstanceData instance(const dem::Vec3& p, const dem::Quat& q, double scale, Rgb c) {
  const dem::Quat n = q.normalized();
  return {{float(p.x()), float(p.y()), float(p.z())},
          {float(n.x()), float(n.y()), float(n.z()), float(n.w())},
          float(scale),
          {c[0], c[1], c[2]}};
}

std::size_t hash_prototypes(const std::vector<dem::ConvexPolyhedron>& prototypes) {
  std::size_t h = prototypes.size();
  for (const auto& p : prototypes)
    for (const auto& v : p.vertices())
      for (int k = 0; k < 3; ++k) h = h * 1000003u ^ std::hash<double>{}(v[k]);
  return h;
}

// The drawn particles a view can see (all of them without occlusion culling), nearest first,
// as instances per prototype
void visible_instances(const FrameScene& scene, const RenderSettings& settings, const ParticleColouring& colouring,
                       const std::vector<std::size_t>& drawn, const std::vector<const ParticleInstance*>& drawn_particles,
                       const Mat4f& clip_from_world, int grid_w, int grid_h, std::size_t prototypes,
                       std::vector<std::vector<InstanceData>>& out) {
  const std::vector<char> hidden = settings.occlusion_culling
                                       ? hidden_particles(scene.prototypes, drawn_particles, clip_from_world, grid_w, grid_h)
                                       : std::vector<char>(drawn.size(), 0);
  std::vector<std::pair<float, std::size_t>> order;  // (clip depth, particle)
  order.reserve(drawn.size());
  const Eigen::RowVector4f depth_row = clip_from_world.row(2), w_row = clip_from_world.row(3);
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    if (hidden[k]) continue;
    const Eigen::Vector4f x = scene.particles[drawn[k]].position_m.cast<float>().homogeneous();
    order.emplace_back(depth_row.dot(x) / w_row.dot(x), drawn[k]);
  }
  std::sort(order.begin(), order.end());  // ties by index: deterministic
  out.assign(prototypes, {});
  for (const auto& [depth, i] : order) {
    const ParticleInstance& p = scene.particles[i];
    out[std::size_t(p.prototype)].push_back(instance(p.position_m, p.orientation, p.size_m, colouring.colours[i]));
  }
}

}  // namespace

GpuMesh::GpuMesh(const TriangleMesh& mesh) : mesh_(mesh) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vertex_buffer_);
  glGenBuffers(1, &instance_buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(MeshVertex)), mesh.vertices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
  glBindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  const struct {
    GLuint location;
    GLint size;
    std::size_t offset;
  } attributes[] = {{2, 3, offsetof(InstanceData, position)},
                    {3, 4, offsetof(InstanceData, orientation)},
                    {4, 1, offsetof(InstanceData, scale)},
                    {5, 3, offsetof(InstanceData, colour)}};
  for (const auto& a : attributes) {
    glEnableVertexAttribArray(a.location);
    glVertexAttribPointer(a.location, a.size, GL_FLOAT, GL_FALSE, sizeof(InstanceData), reinterpret_cast<void*>(a.offset));
    glVertexAttribDivisor(a.location, 1);
  }
  glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
  glDeleteBuffers(1, &instance_buffer_);
  glDeleteBuffers(1, &vertex_buffer_);
  glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::draw(const std::vector<InstanceData>& instances) {
  if (instances.empty() || mesh_.vertices.empty()) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instance_buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(instances.size() * sizeof(InstanceData)), instances.data(), GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLES, 0, GLsizei(mesh_.vertices.size()), GLsizei(instances.size()));
  glBindVertexArray(0);
}

SceneRenderer::SceneRenderer()
    : solid_("solid.vert", "solid.frag"), shadow_("shadow.vert", "shadow.frag"), lines_("lines.vert", "lines.frag") {
  glGenVertexArrays(1, &line_vao_);
  glGenBuffers(1, &line_buffer_);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
}

SceneRenderer::~SceneRenderer() {
  if (shadow_texture_) glDeleteTextures(1, &shadow_texture_);
  if (shadow_fbo_) glDeleteFramebuffers(1, &shadow_fbo_);
  glDeleteBuffers(1, &line_buffer_);
  glDeleteVertexArrays(1, &line_vao_);
}

GpuMesh& SceneRenderer::tool_mesh(const std::string& path) {
  auto& slot = tools_[path];
  if (!slot) slot = std::make_unique<GpuMesh>(load_mesh_file(path));
  return *slot;
}

Bounds SceneRenderer::tool_bounds(const FrameScene& scene, std::size_t tool) {
  Bounds b;
  const ToolMesh& t = scene.tools.at(tool);
  for (const MeshVertex& v : tool_mesh(t.mesh_path).mesh().vertices)
    b.add(t.pose.to_world(dem::Vec3(v.position[0], v.position[1], v.position[2])));
  return b;
}

Bounds SceneRenderer::scene_bounds(const FrameScene& scene) {
  Bounds b;
  for (const ParticleInstance& p : scene.particles) b.add(p.position_m, p.size_m);
  for (const BinPlate& plate : scene.bin_plates)
    for (int i = 0; i < 8; ++i) {
      const dem::Vec3 corner((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
      b.add(plate.centre_m + plate.orientation * corner.cwiseProduct(plate.half_extents_m));
    }
  for (std::size_t t = 0; t < scene.tools.size(); ++t) {
    const Bounds tb = tool_bounds(scene, t);
    b.add(tb.min_m);
    b.add(tb.max_m);
  }
  if (!b.empty()) b.add(dem::Vec3(b.min_m.x(), b.min_m.y(), std::min(b.min_m.z(), scene.floor_height_m)));
  return b;
}

void SceneRenderer::upload_prototypes(const FrameScene& scene) {
  const std::size_t h = hash_prototypes(scene.prototypes);
  if (h == prototype_hash_ && prototypes_.size() == scene.prototypes.size()) return;
  prototypes_.clear();
  for (const auto& p : scene.prototypes) prototypes_.push_back(std::make_unique<GpuMesh>(mesh_of_polyhedron(p)));
  prototype_hash_ = h;
}

void SceneRenderer::ensure_shadow_map(int size_px) {
  if (size_px == shadow_size_px_) return;
  if (!shadow_fbo_) glGenFramebuffers(1, &shadow_fbo_);
  if (!shadow_texture_) glGenTextures(1, &shadow_texture_);
  glBindTexture(GL_TEXTURE_2D, shadow_texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size_px, size_px, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  shadow_size_px_ = size_px;
}

void SceneRenderer::draw_solids(const FrameScene& scene) {
  // particles: one instanced draw per prototype, back faces culled (closed, outward-wound)
  glEnable(GL_CULL_FACE);
  for (std::size_t k = 0; k < prototypes_.size(); ++k) prototypes_[k]->draw(instances_by_prototype_[k]);
  // tool meshes: plates may be wound either way, so both sides are drawn
  glDisable(GL_CULL_FACE);
  for (const ToolMesh& t : scene.tools)
    tool_mesh(t.mesh_path).draw({instance(t.pose.position_m, t.pose.orientation, 1.0, t.colour)});
}

void SceneRenderer::draw(const FrameScene& scene, const RenderSettings& settings, const ParticleColouring& colouring,
                         const ViewMatrices& view, const Bounds& bounds) {
  upload_prototypes(scene);
  const Mat4f light = light_view_projection(kTowardsLight, bounds);
  const Mat4f view_projection = view.projection * view.view;
  // the particles drawn at all; each pass then draws those its view can see (occlusion_cull.h),
  // nearest first, since llvmpipe tests depth before shading
  std::vector<std::size_t> drawn;
  drawn.reserve(scene.particles.size());
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const ParticleInstance& p = scene.particles[i];
    if (p.prototype < 0 || std::size_t(p.prototype) >= prototypes_.size()) continue;
    // cutaway: whole particles on the far side of the section plane, so the cut shows grains, not slices
    if (settings.section_y_m && p.position_m.y() < *settings.section_y_m) continue;
    drawn.push_back(i);
  }
  std::vector<const ParticleInstance*> drawn_particles;
  drawn_particles.reserve(drawn.size());
  for (std::size_t i : drawn) drawn_particles.push_back(&scene.particles[i]);
  GLint target_fbo = 0, viewport[4];
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &target_fbo);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  // the cutaway plane y >= section for meshes and plates (every vertex shader writes gl_ClipDistance[0])
  const std::array<float, 4> keep_all = {0.0f, 0.0f, 0.0f, 1.0f};
  const std::array<float, 4> clip_plane =
      settings.section_y_m ? std::array<float, 4>{0.0f, 1.0f, 0.0f, -float(*settings.section_y_m)} : keep_all;
  glEnable(GL_CLIP_DISTANCE0);

  if (settings.shadows) {
    ensure_shadow_map(settings.shadow_map_px);
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
    glViewport(0, 0, shadow_size_px_, shadow_size_px_);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    shadow_.use();
    glUniformMatrix4fv(shadow_.uniform("light_view_projection"), 1, GL_FALSE, light.data());
    glUniform4fv(shadow_.uniform("clip_plane"), 1, clip_plane.data());
    visible_instances(scene, settings, colouring, drawn, drawn_particles, light, shadow_size_px_, shadow_size_px_,
                      prototypes_.size(), instances_by_prototype_);
    draw_solids(scene);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_fbo));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  }

  visible_instances(scene, settings, colouring, drawn, drawn_particles, view_projection, viewport[2], viewport[3],
                    prototypes_.size(), instances_by_prototype_);
  solid_.use();
  glUniformMatrix4fv(solid_.uniform("view_projection"), 1, GL_FALSE, view_projection.data());
  glUniformMatrix4fv(solid_.uniform("light_view_projection"), 1, GL_FALSE, light.data());
  glUniform4fv(solid_.uniform("clip_plane"), 1, clip_plane.data());
  const Eigen::Vector3f l = kTowardsLight.cast<float>();
  glUniform3f(solid_.uniform("towards_light"), l.x(), l.y(), l.z());
  glUniform1i(solid_.uniform("use_shadows"), settings.shadows ? 1 : 0);
  glUniform1f(solid_.uniform("shadow_texel"), settings.shadows ? 1.0f / float(shadow_size_px_) : 0.0f);
  glUniform1f(solid_.uniform("alpha"), 1.0f);
  glUniform1i(solid_.uniform("shadow_map"), 1);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, settings.shadows ? shadow_texture_ : 0);
  glActiveTexture(GL_TEXTURE0);
  draw_solids(scene);

  draw_floor(scene, bounds, keep_all);

  glUniform4fv(solid_.uniform("clip_plane"), 1, clip_plane.data());

  draw_bin_plates(scene, settings, view_projection, clip_plane);
  glDisable(GL_CLIP_DISTANCE0);  // the overlay's shader writes no clip distance
}

// floor: a thin slab under the scene, twice its footprint; never cut away (it carries the shadows)
void SceneRenderer::draw_floor(const FrameScene& scene, const Bounds& bounds, const std::array<float, 4>& keep_all) {
  glUniform4fv(solid_.uniform("clip_plane"), 1, keep_all.data());
  const dem::Vec3 size = bounds.size(), c = bounds.centre();
  const double thickness = 0.01;
  const dem::Vec3 half(std::max(0.5, size.x()), std::max(0.5, size.y()), 0.5 * thickness);
  glEnable(GL_CULL_FACE);
  GpuMesh slab(mesh_of_box(half));  // a dozen triangles: cheaper to rebuild than to cache
  slab.draw({instance({c.x(), c.y(), scene.floor_height_m - 0.5 * thickness}, dem::Quat::Identity(), 1.0,
                      kFloorColour)});
}

// bin plates last: see-through, no depth writes, so the pile behind shows; their edges as lines
void SceneRenderer::draw_bin_plates(const FrameScene& scene, const RenderSettings& settings,
                                    const Mat4f& view_projection, const std::array<float, 4>& clip_plane) {
  if (settings.plates == PlateStyle::hidden || scene.bin_plates.empty()) return;
  std::vector<float> edge_points;
  glDisable(GL_CULL_FACE);
  for (const BinPlate& plate : scene.bin_plates) {
    const TriangleMesh box = mesh_of_box(plate.half_extents_m);
    if (settings.plates == PlateStyle::transparent) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      glUniform1f(solid_.uniform("alpha"), kPlateAlpha);
      glUniform1i(solid_.uniform("use_shadows"), 0);
      GpuMesh mesh(box);
      mesh.draw({instance(plate.centre_m, plate.orientation, 1.0, kPlateColour)});
    }
    for (const auto& e : box.edges)
      for (const dem::Vec3& p : e) {
        const dem::Vec3 w = plate.centre_m + plate.orientation.normalized() * p;
        edge_points.insert(edge_points.end(), {float(w.x()), float(w.y()), float(w.z())});
      }
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  lines_.use();
  glUniformMatrix4fv(lines_.uniform("view_projection"), 1, GL_FALSE, view_projection.data());
  glUniform4fv(lines_.uniform("clip_plane"), 1, clip_plane.data());
  glUniform4f(lines_.uniform("line_colour"), 0.25f, 0.35f, 0.45f, 1.0f);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(edge_points.size() * sizeof(float)), edge_points.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_LINES, 0, GLsizei(edge_points.size() / 3));
  glBindVertexArray(0);
}

}  // namespace render
