#include "core/render/render.h"

#include <algorithm>
#include <cmath>

#include "core/render/rasterizer.h"

namespace aura::render {
namespace {

// sRGB encoding of a linear value, so the shading gradient looks even on screen.
std::uint8_t ToSrgb8(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(255 * s));
}

Eigen::AlignedBox3d BoundingBox(const std::vector<RenderMesh>& meshes) {
  Eigen::AlignedBox3d box;
  for (const RenderMesh& m : meshes)
    for (int v = 0; v < m.mesh->V.rows(); ++v) box.extend(Eigen::Vector3d(m.mesh->V.row(v).transpose()));
  if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero());
  return box;
}

}  // namespace

absl::Status ValidateRender(const std::vector<RenderMesh>& meshes, const RenderOptions& o) {
  if (o.views.empty()) return absl::InvalidArgumentError("RenderOptions.views is empty");
  if (o.panel_width <= 0 || o.panel_height <= 0 || o.panel_width * o.panel_height > (1 << 24))
    return absl::InvalidArgumentError("RenderOptions panel size " + std::to_string(o.panel_width) + "x" +
                                      std::to_string(o.panel_height) + " must be positive and <= 16M pixels");
  if (o.supersample < 1 || o.supersample > 4)
    return absl::InvalidArgumentError("RenderOptions.supersample must be in [1, 4]");
  if (!(o.margin >= 0 && o.margin < 0.5)) return absl::InvalidArgumentError("RenderOptions.margin must be in [0, 0.5)");
  for (size_t i = 0; i < meshes.size(); ++i) {
    const RenderMesh& m = meshes[i];
    const std::string which = "RenderMesh " + std::to_string(i);
    if (!m.mesh) return absl::InvalidArgumentError(which + " has no mesh");
    if (!(m.opacity > 0 && m.opacity <= 1)) return absl::InvalidArgumentError(which + " opacity must be in (0, 1]");
    if (m.mesh->F.size() > 0 && (m.mesh->F.minCoeff() < 0 || m.mesh->F.maxCoeff() >= m.mesh->V.rows()))
      return absl::InvalidArgumentError(which + " has a face index outside its vertices");
  }
  return absl::OkStatus();
}

absl::StatusOr<Image> RenderImage(const std::vector<RenderMesh>& meshes, const RenderOptions& o) {
  if (absl::Status s = ValidateRender(meshes, o); !s.ok()) return s;
  const int ss = o.supersample;
  const int w = o.panel_width * ss, h = o.panel_height * ss;
  const Eigen::AlignedBox3d box = o.frame ? *o.frame : BoundingBox(meshes);
  // One scale for every panel: the smallest that fits the box in each view.
  double scale = std::numeric_limits<double>::infinity();
  for (View v : o.views) scale = std::min(scale, FittingScale(v, box, w, h, o.margin));

  Image image;
  image.width = o.panel_width * static_cast<int>(o.views.size());
  image.height = o.panel_height;
  image.rgb.assign(3 * static_cast<size_t>(image.width) * image.height, 0);
  for (size_t panel = 0; panel < o.views.size(); ++panel) {
    const OrthoCamera camera = FrameCamera(o.views[panel], box, w, h, o.margin, scale);
    Framebuffer fb(w, h, o.background);
    // Opaque meshes first, so the transparent layer's depth test sees them all.
    for (int pass = 0; pass < 2; ++pass) {
      for (const RenderMesh& m : meshes) {
        if ((m.opacity < 1) != (pass == 1)) continue;
        Style style;
        style.colour = m.colour;
        style.opacity = m.opacity;
        style.smooth = o.smooth;
        style.wireframe = o.wireframe && m.opacity >= 1;
        style.wire_width = static_cast<float>(ss);
        DrawMesh(*m.mesh, camera, style, &fb);
      }
    }
    ResolveTransparency(&fb);
    // Box filter the ss x ss samples of each pixel.
    for (int y = 0; y < o.panel_height; ++y) {
      for (int x = 0; x < o.panel_width; ++x) {
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (int dy = 0; dy < ss; ++dy)
          for (int dx = 0; dx < ss; ++dx) sum += fb.colour[fb.Index(x * ss + dx, y * ss + dy)];
        sum /= static_cast<float>(ss * ss);
        std::uint8_t* px = image.Pixel(static_cast<int>(panel) * o.panel_width + x, y);
        for (int c = 0; c < 3; ++c) px[c] = ToSrgb8(sum[c]);
      }
    }
  }
  return image;
}

absl::Status RenderPng(const std::vector<RenderMesh>& meshes, const RenderOptions& options,
                       const std::string& path) {
  absl::StatusOr<Image> image = RenderImage(meshes, options);
  if (!image.ok()) return image.status();
  return WritePng(*image, path);
}

}  // namespace aura::render
