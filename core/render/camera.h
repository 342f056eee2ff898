// Orthographic preview cameras. Character frame conventions (joints.h): +Y up, the character
// faces +Z, its left side is +X. Screen coordinates are pixels, x to the right, y DOWN (image
// rows), pixel (i, j) covering [i, i+1) x [j, j+1).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aura::render {

// kFront looks at the face (the character's left on the image's right, as when facing a
// person); kSide looks at the character's left side (it faces image-left); kBack from behind;
// kTop from above with the front toward the image bottom; kThreeQuarter from front-left,
// 40 degrees around and 15 degrees above.
enum class View { kFront, kSide, kBack, kTop, kThreeQuarter };

std::string_view ViewName(View view);
// Inverse of ViewName ("front", "side", "back", "top", "three_quarter").
std::optional<View> ParseView(std::string_view name);

struct OrthoCamera {
  // Orthonormal world directions: image right, image up, and toward the camera (depth grows
  // toward the viewer, so a larger Depth() is nearer).
  Eigen::Vector3d right, up, toward;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // (right, up) coordinates at the panel centre, metres
  double pixels_per_metre = 1;
  int width = 1, height = 1;  // panel size, pixels

  // Pixel position (x right, y down) and depth (metres, larger = nearer) of world point p.
  Eigen::Vector3d Project(const Eigen::Vector3d& p) const;
};

// The camera axes of a view, with unit scale and zero centre.
OrthoCamera CameraAxes(View view);

// Extent (metres) of `box` seen in `view`: the 2D bounding box of its 8 corners on the image plane.
Eigen::AlignedBox2d ProjectedExtent(View view, const Eigen::AlignedBox3d& box);

// A camera of `view` centred on `box` whose scale fits the box into a width x height panel
// leaving `margin` (fraction of the panel, each side) free; `pixels_per_metre` overrides the
// fitted scale when > 0 (several panels sharing one scale stay comparable).
OrthoCamera FrameCamera(View view, const Eigen::AlignedBox3d& box, int width, int height,
                        double margin, double pixels_per_metre = 0);

// The largest scale (pixels per metre) at which `box` fits a width x height panel with
// `margin` free in `view`.
double FittingScale(View view, const Eigen::AlignedBox3d& box, int width, int height, double margin);

}  // namespace aura::render
