// Preview pictures of meshes: the entry point of the software renderer (camera.h,
// rasterizer.h, png_io.h). One picture holds one panel per requested view, left to right,
// all panels at the same scale so front and side agree; the camera is orthographic and
// auto-framed on the bounding box of every mesh (or on a given box, so pictures of several
// characters share one scale).
//
//   RenderOptions o;
//   o.views = {View::kFront, View::kSide};
//   absl::Status s = RenderPng({{&body.skin}, {&aura_outer, {0.3f, 0.6f, 1.0f}, 0.35f}}, o, "a.png");
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "absl/status/status.h"
#include "core/common/types.h"
#include "core/render/camera.h"
#include "core/render/png_io.h"

namespace aura::render {

struct RenderMesh {
  const TriMesh* mesh = nullptr;  // not owned; must outlive the call
  Eigen::Vector3f colour{0.85f, 0.68f, 0.55f};  // linear RGB in [0, 1]
  float opacity = 1;  // (0, 1]; below 1 the mesh is a semi-transparent layer (nearest surface only)
};

struct RenderOptions {
  std::vector<View> views = {View::kFront};
  int panel_width = 400, panel_height = 800;  // pixels per view
  double margin = 0.05;                        // free fraction of each panel side
  bool smooth = true;                          // Gouraud; false: flat faces
  bool wireframe = false;                      // triangle edges over opaque meshes
  int supersample = 2;                         // n x n samples per pixel (anti-aliasing), >= 1
  Eigen::Vector3f background{0.96f, 0.96f, 0.96f};
  std::optional<Eigen::AlignedBox3d> frame;    // box to frame instead of the meshes' own
};

// OK, or INVALID_ARGUMENT naming the first bad field: no views, a panel size outside
// [1, 16M pixels], supersample outside [1, 4], margin outside [0, 0.5), a null mesh, an
// opacity outside (0, 1] or a face index outside its mesh's vertices.
absl::Status ValidateRender(const std::vector<RenderMesh>& meshes, const RenderOptions& options);

// The picture: views.size() * panel_width by panel_height pixels.
absl::StatusOr<Image> RenderImage(const std::vector<RenderMesh>& meshes, const RenderOptions& options);

// RenderImage written to `path` as PNG.
absl::Status RenderPng(const std::vector<RenderMesh>& meshes, const RenderOptions& options,
                       const std::string& path);

}  // namespace aura::render
