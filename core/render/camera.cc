#include "core/render/camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace aura::render {
namespace {

constexpr std::array<std::string_view, 5> kViewNames = {"front", "side", "back", "top",
                                                        "three_quarter"};

// Right-handed screen basis from the direction toward the camera and a world up hint.
OrthoCamera FromToward(const Eigen::Vector3d& toward, const Eigen::Vector3d& up_hint) {
  OrthoCamera c;
  c.toward = toward.normalized();
  c.right = up_hint.cross(c.toward).normalized();
  c.up = c.toward.cross(c.right);
  return c;
}

}  // namespace

std::string_view ViewName(View view) { return kViewNames[static_cast<int>(view)]; }

std::optional<View> ParseView(std::string_view name) {
  for (size_t i = 0; i < kViewNames.size(); ++i)
    if (kViewNames[i] == name) return static_cast<View>(i);
  return std::nullopt;
}

Eigen::Vector3d OrthoCamera::Project(const Eigen::Vector3d& p) const {
  const double x = (p.dot(right) - centre.x()) * pixels_per_metre + 0.5 * width;
  const double y = 0.5 * height - (p.dot(up) - centre.y()) * pixels_per_metre;
  return {x, y, p.dot(toward)};
}

OrthoCamera CameraAxes(View view) {
  const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
  switch (view) {
    case View::kFront: return FromToward(Eigen::Vector3d::UnitZ(), Y);
    case View::kSide: return FromToward(Eigen::Vector3d::UnitX(), Y);
    case View::kBack: return FromToward(-Eigen::Vector3d::UnitZ(), Y);
    case View::kTop: return FromToward(Y, -Eigen::Vector3d::UnitZ());
    case View::kThreeQuarter: {
      const double az = 40 * std::numbers::pi / 180, el = 15 * std::numbers::pi / 180;
      return FromToward({std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)}, Y);
    }
  }
  return FromToward(Eigen::Vector3d::UnitZ(), Y);
}

Eigen::AlignedBox2d ProjectedExtent(View view, const Eigen::AlignedBox3d& box) {
  const OrthoCamera c = CameraAxes(view);
  Eigen::AlignedBox2d out;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    out.extend(Eigen::Vector2d(p.dot(c.right), p.dot(c.up)));
  }
  return out;
}

double FittingScale(View view, const Eigen::AlignedBox3d& box, int width, int height, double margin) {
  const Eigen::Vector2d extent = ProjectedExtent(view, box).sizes().cwiseMax(1e-9);
  const double free = std::max(1e-3, 1 - 2 * margin);
  return std::min(width * free / extent.x(), height * free / extent.y());
}

OrthoCamera FrameCamera(View view, const Eigen::AlignedBox3d& box, int width, int height,
                        double margin, double pixels_per_metre) {
  OrthoCamera c = CameraAxes(view);
  c.width = width;
  c.height = height;
  c.centre = ProjectedExtent(view, box).center();
  c.pixels_per_metre = pixels_per_metre > 0 ? pixels_per_metre : FittingScale(view, box, width, height, margin);
  return c;
}

}  // namespace aura::render
