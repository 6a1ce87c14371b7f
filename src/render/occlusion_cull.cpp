#include "render/occlusion_cull.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace render {

namespace {

struct Point {
  double x, y;
};

double cross(const Point& o, const Point& a, const Point& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// convex hull, counter-clockwise (Andrew's monotone chain); points is reordered
std::vector<Point> hull(std::vector<Point>& points) {
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Point> h(2 * points.size());
  std::size_t k = 0;
  for (const Point& p : points) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
    h[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], points[i]) <= 0) --k;
    h[k++] = points[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

// where the horizontal line at y crosses the convex polygon: [left, right], empty if left > right
std::array<double, 2> span_at(const std::vector<Point>& polygon, double y) {
  double left = std::numeric_limits<double>::infinity(), right = -left;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % polygon.size()];
    if ((a.y - y) * (b.y - y) > 0 || a.y == b.y) continue;
    const double x = a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x);
    left = std::min(left, x), right = std::max(right, x);
  }
  return {left, right};
}

}  // namespace

std::vector<char> hidden_particles(const std::vector<dem::ConvexPolyhedron>& prototypes,
                                   const std::vector<const ParticleInstance*>& particles, const Mat4f& m,
                                   int width_px, int height_px) {
  std::vector<char> hidden(particles.size(), 0);
  const Eigen::Matrix4d clip = m.cast<double>();
  if ((clip.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9 || width_px < 1 || height_px < 1) return hidden;
  // world -> (cell x, cell y, clip depth): affine for an orthographic view
  Eigen::Matrix<double, 3, 4> to_cells;
  to_cells.row(0) = 0.5 * width_px * (clip.row(0) + clip.row(3));
  to_cells.row(1) = 0.5 * height_px * (clip.row(1) + clip.row(3));
  to_cells.row(2) = clip.row(2);

  struct Projected {
    std::vector<Point> silhouette;
    double near_depth, far_depth;
    double x0, y0, x1, y1;  // bounding box (cells)
  };
  std::vector<Projected> p(particles.size());
  std::vector<Point> points;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const ParticleInstance& q = *particles[k];
    const dem::Mat3 r = q.orientation.normalized().toRotationMatrix() * q.size_m;
    points.clear();
    Projected& out = p[k];
    out.near_depth = std::numeric_limits<double>::infinity(), out.far_depth = -out.near_depth;
    for (const dem::Vec3& v : prototypes[std::size_t(q.prototype)].vertices()) {
      const Eigen::Vector3d c = to_cells * (q.position_m + r * v).homogeneous();
      points.push_back({c.x(), c.y()});
      out.near_depth = std::min(out.near_depth, c.z()), out.far_depth = std::max(out.far_depth, c.z());
    }
    out.silhouette = hull(points);
    out.x0 = out.y0 = std::numeric_limits<double>::infinity(), out.x1 = out.y1 = -out.x0;
    for (const Point& s : out.silhouette)
      out.x0 = std::min(out.x0, s.x), out.x1 = std::max(out.x1, s.x), out.y0 = std::min(out.y0, s.y), out.y1 = std::max(out.y1, s.y);
  }

  // nearest sure cover of each cell [x, x+1) x [y, y+1); float depths rounded away from the eye
  const float far = std::numeric_limits<float>::infinity();
  std::vector<float> cover(std::size_t(width_px) * height_px, far);
  for (const Projected& q : p) {
    if (q.silhouette.size() < 3) continue;
    const float depth = std::nextafter(float(q.far_depth), far);
    const int y_begin = std::max(0, int(std::ceil(q.y0))), y_end = std::min(height_px, int(std::floor(q.y1)));
    for (int y = y_begin; y < y_end; ++y) {
      // a convex polygon holds the cell row's vertical extent where it holds both its edges
      const auto a = span_at(q.silhouette, y), b = span_at(q.silhouette, y + 1);
      const int x_begin = std::max(0, int(std::ceil(std::max(a[0], b[0])))),
                x_end = std::min(width_px, int(std::floor(std::min(a[1], b[1]))));
      for (int x = x_begin; x < x_end; ++x) {
        float& c = cover[std::size_t(y) * width_px + x];
        c = std::min(c, depth);
      }
    }
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Projected& q = p[k];
    const int x0 = int(std::floor(q.x0)) - 1, x1 = int(std::floor(q.x1)) + 1;
    const int y0 = int(std::floor(q.y0)) - 1, y1 = int(std::floor(q.y1)) + 1;
    if (x0 < 0 || y0 < 0 || x1 >= width_px || y1 >= height_px) continue;  // at the border: keep
    bool covered = true;
    for (int y = y0; y <= y1 && covered; ++y)
      for (int x = x0; x <= x1; ++x)
        if (!(double(cover[std::size_t(y) * width_px + x]) < q.near_depth)) {
          covered = false;
          break;
        }
    hidden[k] = covered ? 1 : 0;
  }
  return hidden;
}

}  // namespace render
