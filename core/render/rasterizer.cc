#include "core/render/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aura::render {
namespace {

using Vec3 = Eigen::Vector3d;

// The light: a head light raised a little and from the image's upper left, so that surfaces
// facing the viewer are bright and the silhouettes and creases shade off (a pure head light
// makes a front view look flat).
Vec3 LightDirection(const OrthoCamera& c) {
  return (c.toward + 0.35 * c.up - 0.25 * c.right).normalized();
}

double Lambert(const Vec3& n, const Vec3& light, float ambient) {
  return ambient + (1 - ambient) * std::abs(n.dot(light));
}

// Area-weighted vertex normals (unnormalised face normals summed).
std::vector<Vec3> VertexNormals(const TriMesh& m) {
  std::vector<Vec3> n(m.V.rows(), Vec3::Zero());
  for (int f = 0; f < m.F.rows(); ++f) {
    const Vec3 a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const Vec3 fn = (b - a).cross(c - a);
    for (int i = 0; i < 3; ++i) n[m.F(f, i)] += fn;
  }
  for (Vec3& v : n) v = v.norm() > 0 ? v.normalized() : Vec3::UnitY();
  return n;
}

}  // namespace

Framebuffer::Framebuffer(int w, int h, const Eigen::Vector3f& background)
    : width(w), height(h), colour(static_cast<size_t>(w) * h, background),
      depth(static_cast<size_t>(w) * h, -std::numeric_limits<float>::infinity()),
      glass_colour(static_cast<size_t>(w) * h, Eigen::Vector3f::Zero()),
      glass_depth(static_cast<size_t>(w) * h, -std::numeric_limits<float>::infinity()),
      glass_alpha(static_cast<size_t>(w) * h, 0.0f) {}

void DrawMesh(const TriMesh& mesh, const OrthoCamera& camera, const Style& style, Framebuffer* fb) {
  const Vec3 light = LightDirection(camera);
  const bool glass = style.opacity < 1;
  std::vector<Vec3> screen(mesh.V.rows());
  for (int v = 0; v < mesh.V.rows(); ++v) screen[v] = camera.Project(mesh.V.row(v).transpose());
  std::vector<double> vertex_light;
  if (style.smooth) {
    const std::vector<Vec3> normals = VertexNormals(mesh);
    vertex_light.resize(normals.size());
    for (size_t v = 0; v < normals.size(); ++v) vertex_light[v] = Lambert(normals[v], light, style.ambient);
  }
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const int i0 = mesh.F(f, 0), i1 = mesh.F(f, 1), i2 = mesh.F(f, 2);
    const Vec3 &s0 = screen[i0], &s1 = screen[i1], &s2 = screen[i2];
    // Twice the signed screen area; its sign only reflects which side faces the camera.
    const double area = (s1.x() - s0.x()) * (s2.y() - s0.y()) - (s1.y() - s0.y()) * (s2.x() - s0.x());
    if (std::abs(area) < 1e-12) continue;
    double flat = 0;
    if (!style.smooth) {
      const Vec3 a = mesh.V.row(i0), b = mesh.V.row(i1), c = mesh.V.row(i2);
      flat = Lambert((b - a).cross(c - a).normalized(), light, style.ambient);
    }
    // Distance (pixels) from vertex k to the opposite edge: barycentric b_k times it is the
    // distance of a pixel to that edge, which is how the wireframe is found.
    const double h0 = std::abs(area) / (s2 - s1).head<2>().norm();
    const double h1 = std::abs(area) / (s0 - s2).head<2>().norm();
    const double h2 = std::abs(area) / (s1 - s0).head<2>().norm();
    const int x_lo = std::max(0, static_cast<int>(std::floor(std::min({s0.x(), s1.x(), s2.x()}))));
    const int x_hi = std::min(fb->width - 1, static_cast<int>(std::ceil(std::max({s0.x(), s1.x(), s2.x()}))));
    const int y_lo = std::max(0, static_cast<int>(std::floor(std::min({s0.y(), s1.y(), s2.y()}))));
    const int y_hi = std::min(fb->height - 1, static_cast<int>(std::ceil(std::max({s0.y(), s1.y(), s2.y()}))));
    for (int y = y_lo; y <= y_hi; ++y) {
      for (int x = x_lo; x <= x_hi; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Barycentric coordinates by edge functions; a pixel centre exactly on a shared edge
        // goes to both triangles, which the depth test resolves.
        const double b0 = ((s1.x() - px) * (s2.y() - py) - (s1.y() - py) * (s2.x() - px)) / area;
        const double b1 = ((s2.x() - px) * (s0.y() - py) - (s2.y() - py) * (s0.x() - px)) / area;
        const double b2 = 1 - b0 - b1;
        if (b0 < 0 || b1 < 0 || b2 < 0) continue;
        const float z = static_cast<float>(b0 * s0.z() + b1 * s1.z() + b2 * s2.z());
        const int idx = fb->Index(x, y);
        if (z <= fb->depth[idx]) continue;
        if (glass && z <= fb->glass_depth[idx]) continue;
        const double shade = style.smooth
                                 ? b0 * vertex_light[i0] + b1 * vertex_light[i1] + b2 * vertex_light[i2]
                                 : flat;
        Eigen::Vector3f c = style.colour * static_cast<float>(shade);
        if (style.wireframe && std::min({b0 * h0, b1 * h1, b2 * h2}) < 0.5 * style.wire_width) {
          c = style.wire_colour;
        }
        if (glass) {
          fb->glass_depth[idx] = z;
          fb->glass_colour[idx] = c;
          fb->glass_alpha[idx] = style.opacity;
        } else {
          fb->depth[idx] = z;
          fb->colour[idx] = c;
        }
      }
    }
  }
}

void ResolveTransparency(Framebuffer* fb) {
  for (size_t i = 0; i < fb->colour.size(); ++i) {
    // A glass fragment drawn before an opaque surface in front of it must not show.
    if (fb->glass_alpha[i] <= 0 || fb->glass_depth[i] <= fb->depth[i]) continue;
    const float a = fb->glass_alpha[i];
    fb->colour[i] = (1 - a) * fb->colour[i] + a * fb->glass_colour[i];
  }
  std::fill(fb->glass_alpha.begin(), fb->glass_alpha.end(), 0.0f);
}

}  // namespace aura::render
