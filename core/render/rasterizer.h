// Z-buffered triangle rasteriser for the preview renderer: Lambert shading under a head light
// (flat per face or Gouraud per vertex), an optional wireframe overlay drawn in the same pass
// (so hidden edges stay hidden), and one semi-transparent layer composited over the opaque
// image (the nearest transparent surface per pixel, e.g. an aura's outer shell over the body).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/common/types.h"
#include "core/render/camera.h"

namespace aura::render {

// Linear RGB in [0, 1] plus a depth per pixel, row-major, row 0 at the top.
struct Framebuffer {
  Framebuffer(int width, int height, const Eigen::Vector3f& background);
  int width, height;
  std::vector<Eigen::Vector3f> colour;
  std::vector<float> depth;  // larger = nearer (OrthoCamera::Project); -inf where empty
  // The transparent layer: nearest transparent fragment per pixel and its opacity (0 = none).
  std::vector<Eigen::Vector3f> glass_colour;
  std::vector<float> glass_depth, glass_alpha;
  int Index(int x, int y) const { return y * width + x; }
};

struct Style {
  Eigen::Vector3f colour{0.8f, 0.7f, 0.6f};
  float opacity = 1;        // < 1: drawn into the transparent layer
  bool smooth = true;       // Gouraud (per-vertex normals) instead of flat faces
  bool wireframe = false;   // darken pixels within wire_width / 2 of a triangle edge
  float wire_width = 1;     // pixels
  Eigen::Vector3f wire_colour{0.15f, 0.15f, 0.2f};
  float ambient = 0.25f;    // fraction of the colour lit regardless of orientation
};

// Rasterises `mesh` (any triangle soup; closed meshes need no culling because the depth test
// hides their far side) seen by `camera` into `fb`. Both faces are lit (|n . l|) so an open
// or inside-out mesh is still visible; inverted normals show where the mesh is wrongly oriented
// only through depth, not shading.
void DrawMesh(const TriMesh& mesh, const OrthoCamera& camera, const Style& style, Framebuffer* fb);

// Composites the transparent layer over the opaque colours (alpha blending), in place.
void ResolveTransparency(Framebuffer* fb);

}  // namespace aura::render
