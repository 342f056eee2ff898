#include "core/body/template_skin.h"

#include <chrono>
#include <cmath>
#include <string>

#include "core/body/narrow_band.h"
#include "core/geometry/iso_surface.h"
#include "core/geometry/remesh.h"
#include "core/geometry/scalar_grid.h"

namespace aura {

TriMesh MeshTemplateSkin(const ImplicitBody& body, const TemplateSkinOptions& options,
                         const std::function<void(std::string_view)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  auto report = [&](const std::string& s) {
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!progress) return;
    // Appended piecewise: GCC 12 misreports -Wrestrict on a chain of string operator+.
    std::string line = std::to_string(static_cast<int>(ms));
    line.append(" ms: ").append(s);
    progress(line);
  };
  ScalarGrid grid = MakeGrid(body.BoxMin(), body.BoxMax(), options.grid_spacing);
  report("sampling implicit body on " + std::to_string(grid.dims.x()) + "x" +
         std::to_string(grid.dims.y()) + "x" + std::to_string(grid.dims.z()) + " grid");
  const NarrowBandStats band = FillGridNearSurface(&grid, [&](const Eigen::Vector3d& p) { return body.Value(p); });
  report("evaluated " + std::to_string(band.evaluated) + " of " + std::to_string(band.total) +
         " samples (narrow band)");
  const TriMesh fine = ExtractIsoSurface(grid, 0.0);
  grid = ScalarGrid();  // release the samples before remeshing
  report("iso-surface: " + std::to_string(fine.V.rows()) + " vertices");

  // Edge length L(p) = scale * relative(p). A surface patch of area A meshed with equilateral
  // triangles of edge L holds A / (sqrt(3)/2 L^2) vertices; choose the scale so the sum over
  // the surface (sampled on every 8th fine face) meets the target.
  double count_at_unit_scale = 0;
  for (int f = 0; f < fine.F.rows(); f += 8) {
    const Eigen::Vector3d a = fine.V.row(fine.F(f, 0)), b = fine.V.row(fine.F(f, 1)),
                          c = fine.V.row(fine.F(f, 2));
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const double rel = body.RelativeEdgeLength((a + b + c) / 3);
    count_at_unit_scale += 8 * area / (std::sqrt(3.0) / 2 * rel * rel);
  }
  const double scale = std::sqrt(count_at_unit_scale / options.target_vertices);
  report("trunk edge length " + std::to_string(scale * 1000) + " mm");

  RemeshOptions opt;
  opt.target_edge_length = [&](const Eigen::Vector3d& p) {
    return scale * body.RelativeEdgeLength(p);
  };
  opt.project = [&](const Eigen::Vector3d& p) { return body.Project(p); };
  opt.iterations = options.remesh_iterations;
  TriMesh out = Remesh(fine, opt);
  report("remeshed: " + std::to_string(out.V.rows()) + " vertices, " +
         std::to_string(out.F.rows()) + " triangles");
  return out;
}

}  // namespace aura
