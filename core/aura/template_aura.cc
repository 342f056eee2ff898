#include "core/aura/template_aura.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "core/aura/crease_layer.h"
#include "core/aura/tetgen_runner.h"
#include "core/geometry/iso_surface.h"
#include "core/geometry/mesh_topology.h"
#include "core/geometry/remesh.h"
#include "core/geometry/signed_distance_grid.h"
#include "core/geometry/tetrahedron.h"
#include "core/geometry/triangle_tree.h"

namespace aura {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Newton steps on the trilinear interpolant toward {Sample == iso}: the exact iso-surface of
// the grid, which is what the remesher must stay on.
Eigen::Vector3d ProjectToIso(const ScalarGrid& grid, double iso, Eigen::Vector3d x) {
  for (int it = 0; it < 8; ++it) {
    const double f = grid.Sample(x) - iso;
    if (std::abs(f) < 1e-7) break;
    const Eigen::Vector3d g = grid.Gradient(x);
    const double g2 = g.squaredNorm();
    if (g2 < 1e-12) break;
    // Distance gradients have unit length; clamping the step to a cell keeps a bad gradient
    // (on a crease of the interpolant) from throwing the vertex across the shell.
    Eigen::Vector3d step = (f / g2) * g;
    if (step.norm() > grid.spacing) step *= grid.spacing / step.norm();
    x -= step;
  }
  return x;
}

// A point surely inside the skin: the grid sample of most negative signed distance, i.e. the
// centre of the largest inscribed ball the grid resolves (deep in the torso for a body).
absl::StatusOr<Eigen::Vector3d> DeepestInsidePoint(const ScalarGrid& grid) {
  const auto it = std::min_element(grid.values.begin(), grid.values.end());
  const std::size_t idx = static_cast<std::size_t>(it - grid.values.begin());
  const int nx = grid.dims.x(), ny = grid.dims.y();
  const int i = static_cast<int>(idx % nx), j = static_cast<int>((idx / nx) % ny),
            k = static_cast<int>(idx / (static_cast<std::size_t>(nx) * ny));
  if (*it >= 0)
    return absl::InvalidArgumentError("BuildTemplateAura: the skin encloses no grid sample");
  return grid.Point(i, j, k);
}

absl::Status RequireClosed(const TriMesh& mesh, const char* what) {
  const MeshTopologyReport topo = AnalyzeTopology(mesh);
  if (!topo.closed_manifold() || topo.components != 1)
    return absl::InternalError(std::string("BuildTemplateAura: ") + what +
                               " is not one closed manifold: " + topo.Describe());
  return absl::OkStatus();
}

// The options and the skin the build can start from.
absl::Status CheckInputs(const TriMesh& skin, const AuraOptions& options) {
  if (const absl::Status s = options.Validate(); !s.ok())
    return absl::InvalidArgumentError("BuildTemplateAura: " + std::string(s.message()));
  const MeshTopologyReport topo = AnalyzeTopology(skin);
  if (!topo.closed_manifold())
    return absl::InvalidArgumentError("BuildTemplateAura: skin is not a closed manifold: " +
                                      topo.Describe());
  if (EnclosedVolume(skin) <= 0)
    return absl::InvalidArgumentError("BuildTemplateAura: skin faces point inward");
  return absl::OkStatus();
}

// Steps 1-3: the skin's signed distance grid and the remeshed offset surface at d.
struct OffsetSurface {
  ScalarGrid grid;
  TriMesh outer;
};

absl::StatusOr<OffsetSurface> BuildOffsetSurface(const TriMesh& skin, const AuraOptions& options,
                                                 const ProgressCallback& tell,
                                                 AuraBuildReport* rep) {
  const double d = options.offset_m;
  OffsetSurface out;
  tell("signed distance grid", 0.0);
  auto t = Clock::now();
  // Exact samples only where the iso-surface at d can cross (narrow band), bounds elsewhere.
  out.grid = ComputeSignedDistanceGrid(skin, options.grid_spacing_m, d + 4 * options.grid_spacing_m,
                                       d + 2 * options.grid_spacing_m);
  rep->seconds_grid = Since(t);

  tell("offset surface", 0.4);
  t = Clock::now();
  const TriMesh iso = ExtractIsoSurface(out.grid, d);
  if (absl::Status s = RequireClosed(iso, "the offset iso-surface"); !s.ok()) return s;
  rep->seconds_iso = Since(t);

  tell("remesh offset surface", 0.45);
  t = Clock::now();
  RemeshOptions ro;
  ro.iterations = options.remesh_iterations;
  ro.target_edge_length = [L = options.outer_edge_length_m](const Eigen::Vector3d&) { return L; };
  const ScalarGrid& grid = out.grid;
  ro.project = [&grid, d](const Eigen::Vector3d& x) { return ProjectToIso(grid, d, x); };
  out.outer = Remesh(iso, ro);
  if (absl::Status s = RequireClosed(out.outer, "the remeshed offset surface"); !s.ok()) return s;
  rep->seconds_remesh = Since(t);
  return out;
}

// The PLC of step 4: skin (marker 1) and outer surface (marker 2), a hole inside the body.
absl::StatusOr<TetgenInput> ShellInput(const TriMesh& skin, const OffsetSurface& offset) {
  const TriMesh& outer = offset.outer;
  const int ns = static_cast<int>(skin.V.rows()), no = static_cast<int>(outer.V.rows());
  TetgenInput in;
  in.points.resize(ns + no, 3);
  in.points << skin.V, outer.V;
  in.facets.resize(skin.F.rows() + outer.F.rows(), 3);
  in.facets << skin.F, (outer.F.array() + ns).matrix();
  in.facet_markers.assign(skin.F.rows(), 1);
  in.facet_markers.resize(in.facets.rows(), 2);
  absl::StatusOr<Eigen::Vector3d> hole = DeepestInsidePoint(offset.grid);
  if (!hole.ok()) return hole.status();
  in.holes = hole->transpose();
  return in;
}

// TetGen on `in` with `points` as interior points, tets oriented positively.
absl::StatusOr<TetgenOutput> RunShellTetgen(TetgenInput* in, const AuraOptions& options,
                                            const std::vector<Eigen::Vector3d>& points) {
  in->interior_points.resize(points.size(), 3);
  for (size_t i = 0; i < points.size(); ++i) in->interior_points.row(i) = points[i].transpose();
  absl::StatusOr<TetgenOutput> out =
      RunTetgen(*in, TetgenSwitches(options.tetgen_radius_edge, options.tetgen_min_dihedral_deg),
                options.tetgen_program);
  if (!out.ok()) return out;
  // TetGen's own orientation convention differs from ours; normalise per tet.
  for (int k = 0; k < out->T.rows(); ++k)
    if (SignedVolume(out->V.row(out->T(k, 0)), out->V.row(out->T(k, 1)), out->V.row(out->T(k, 2)),
                     out->V.row(out->T(k, 3))) < 0)
      std::swap(out->T(k, 2), out->T(k, 3));
  return out;
}

// The centroid of each pinned tet that is clear of the skin by a fifth of the tet's mean edge
// (the wedges in concave folds of the skin are not: TetGen will not take a point that close
// to a kept facet; the star insertion handles those).
std::vector<Eigen::Vector3d> ClearCentroids(const TetgenOutput& tg, const std::vector<int>& pinned,
                                            const TriangleTree& tree) {
  std::vector<Eigen::Vector3d> out;
  for (int k : pinned) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double edge = 0;
    for (int i = 0; i < 4; ++i) {
      c += tg.V.row(tg.T(k, i)).transpose() / 4;
      for (int j = i + 1; j < 4; ++j)
        edge += (tg.V.row(tg.T(k, i)) - tg.V.row(tg.T(k, j))).norm() / 6;
    }
    if (tree.SignedDistance(c) > 0.2 * edge) out.push_back(c);
  }
  return out;
}

// Step 4. A tet with all four vertices on the skin cannot be moved by the ARAP fit (every
// vertex pinned), so a character whose crease closes a little more than the template's
// inverts it (crease_layer.h). First run: find where TetGen bridges creases with such tets;
// then a layer of free points just off the skin there and a few centroid points for what
// remains (the 2-3 flips for the last ones follow in RemoveAllSkinTets).
absl::StatusOr<TetgenOutput> TetrahedraliseShell(const TriMesh& skin, const TriangleTree& tree,
                                                 const AuraOptions& options, TetgenInput* in,
                                                 AuraBuildReport* rep) {
  const int ns = static_cast<int>(skin.V.rows());
  std::vector<Eigen::Vector3d> extra;
  absl::StatusOr<TetgenOutput> first = RunShellTetgen(in, options, extra);
  if (!first.ok()) return first;
  TetgenOutput tg = *std::move(first);
  std::vector<int> pinned = AllSkinTets(tg.T, ns);
  rep->all_skin_tets_initial = static_cast<int>(pinned.size());
  for (int round = 0; round < options.crease_rounds && !pinned.empty(); ++round) {
    std::vector<Eigen::Vector3d> points = extra;
    int added_centroids = 0;
    if (round == 0) {
      std::vector<int> verts;
      for (int k : pinned)
        for (int i = 0; i < 4; ++i) verts.push_back(tg.T(k, i));
      points = CreaseLayerPoints(skin, tree, verts, options.crease);
    } else {
      // What the layer missed.
      const std::vector<Eigen::Vector3d> centroids = ClearCentroids(tg, pinned, tree);
      added_centroids = static_cast<int>(centroids.size());
      points.insert(points.end(), centroids.begin(), centroids.end());
      if (added_centroids == 0) break;
    }
    // TetGen 1.5 can crash on a point set it dislikes; then keep the last good mesh and let
    // the flips and star insertions finish the job.
    absl::StatusOr<TetgenOutput> next = RunShellTetgen(in, options, points);
    if (!next.ok()) {
      ++rep->crease_tetgen_failures;
      break;
    }
    tg = *std::move(next);
    extra = std::move(points);
    if (round == 0) rep->crease_points = static_cast<int>(extra.size());
    rep->centroid_points += added_centroids;
    pinned = AllSkinTets(tg.T, ns);
    ++rep->crease_tetgen_runs;
  }
  rep->all_skin_tets_after_tetgen = static_cast<int>(pinned.size());
  return tg;
}

// The last all-skin tets: 2-3 flips alternating with star insertions (a star insertion
// changes the neighbourhood a flip needs, and back); then, with split_skin_chords, the
// chords split. Fails unless none is left or options allow them.
absl::Status RemoveAllSkinTets(const TriMesh& skin, const AuraOptions& options, TetgenOutput* tg,
                               AuraBuildReport* rep) {
  const int ns = static_cast<int>(skin.V.rows());
  if (rep->all_skin_tets_after_tetgen > 0) {
    const FlipReport flips =
        FlipOutAllSkinTets(tg->V, ns, options.min_tet_volume_m3, options.min_dihedral_deg, &tg->T);
    rep->all_skin_flips = flips.flips;
    for (int pass = 0; pass < 3 && !AllSkinTets(tg->T, ns).empty(); ++pass) {
      int inserted = 0;
      StarInsertIntoAllSkinTets(ns, options.min_tet_volume_m3, options.min_dihedral_deg, &tg->V,
                                &tg->T, &inserted);
      rep->all_skin_star_points += inserted;
      rep->all_skin_flips +=
          FlipOutAllSkinTets(tg->V, ns, options.min_tet_volume_m3, options.min_dihedral_deg, &tg->T)
              .flips;
    }
  }
  if (options.split_skin_chords)
    rep->skin_chords_split = SplitSkinChords(skin.F, ns, &tg->V, &tg->T);
  rep->all_skin_tets_remaining = static_cast<int>(AllSkinTets(tg->T, ns).size());
  if (rep->all_skin_tets_remaining > 0 && !options.allow_all_skin_tets)
    return absl::InternalError(
        "BuildTemplateAura: " + std::to_string(rep->all_skin_tets_remaining) +
        " tets have all four vertices on the skin (the ARAP fit could not move them) after " +
        std::to_string(rep->crease_tetgen_runs) + " crease rounds and " +
        std::to_string(rep->all_skin_flips) + " flips; raise crease_rounds or refine the skin");
  return absl::OkStatus();
}

// TetGen can leave an added (crease) point outside every tet; such a free vertex would make
// the weights and the ARAP system singular, so unused vertices past the first `num_kept`
// (skin and outer surface: they come first and are all used) are dropped.
void DropUnusedVertices(int num_kept, TetgenOutput* tg) {
  std::vector<int> used(tg->V.rows(), 0);
  for (Eigen::Index t = 0; t < tg->T.rows(); ++t)
    for (int k = 0; k < 4; ++k) used[tg->T(t, k)] = 1;
  std::vector<int> new_index(tg->V.rows(), -1);
  int n = 0;
  for (Eigen::Index v = 0; v < tg->V.rows(); ++v)
    if (v < num_kept || used[v]) new_index[v] = n++;
  if (n == tg->V.rows()) return;
  Vertices kept(n, 3);
  for (Eigen::Index v = 0; v < tg->V.rows(); ++v)
    if (new_index[v] >= 0) kept.row(new_index[v]) = tg->V.row(v);
  for (Eigen::Index t = 0; t < tg->T.rows(); ++t)
    for (int k = 0; k < 4; ++k) tg->T(t, k) = new_index[tg->T(t, k)];
  tg->V = std::move(kept);
}

// Step 5: the aura mesh with its exact rest distances, checked against the skin and the
// quality bounds.
absl::StatusOr<AuraMesh> CheckedAura(const TriMesh& skin, const TriMesh& outer,
                                     const TriangleTree& tree, TetgenOutput tg,
                                     const AuraOptions& options, AuraBuildReport* rep) {
  const int ns = static_cast<int>(skin.V.rows());
  AuraMesh aura;
  aura.V = std::move(tg.V);
  aura.T = std::move(tg.T);
  aura.num_skin_vertices = ns;
  aura.outer_faces = (outer.F.array() + ns).matrix();
  // Exact distances to the skin (the grid's interpolant is off by up to a spacing near it).
  aura.rest_signed_distance.resize(aura.V.rows());
  for (int v = 0; v < aura.V.rows(); ++v)
    aura.rest_signed_distance[v] =
        v < ns ? 0.0 : std::max(0.0, tree.SignedDistance(aura.V.row(v).transpose()));
  if (const std::string err = ValidateAuraMesh(aura, skin, options.min_tet_volume_m3);
      !err.empty())
    return absl::InternalError("BuildTemplateAura: TetGen output rejected: " + err);
  rep->quality = MeasureTetMesh(aura.V, aura.T);
  if (rep->quality.min_dihedral_deg < options.min_dihedral_deg)
    return absl::InternalError("BuildTemplateAura: a tet has a dihedral angle of " +
                               std::to_string(rep->quality.min_dihedral_deg) + " deg < " +
                               std::to_string(options.min_dihedral_deg) +
                               "; raise tetgen_min_dihedral_deg or refine the outer surface");
  return aura;
}

}  // namespace

absl::StatusOr<AuraMesh> BuildTemplateAura(const TriMesh& skin, const AuraOptions& options,
                                           const ProgressCallback& progress,
                                           AuraBuildReport* report) {
  const auto start = Clock::now();
  if (absl::Status s = CheckInputs(skin, options); !s.ok()) return s;
  const ProgressCallback tell = [&](std::string_view stage, double f) {
    if (progress) progress(stage, f);
  };
  AuraBuildReport rep;
  absl::StatusOr<OffsetSurface> offset = BuildOffsetSurface(skin, options, tell, &rep);
  if (!offset.ok()) return offset.status();

  tell("tetgen", 0.6);
  const auto t = Clock::now();
  absl::StatusOr<TetgenInput> in = ShellInput(skin, *offset);
  if (!in.ok()) return in.status();
  const TriangleTree tree(skin);
  absl::StatusOr<TetgenOutput> tg = TetrahedraliseShell(skin, tree, options, &*in, &rep);
  if (!tg.ok()) return tg.status();
  const absl::Status removed = RemoveAllSkinTets(skin, options, &*tg, &rep);
  rep.seconds_tetgen = Since(t);
  if (!removed.ok()) return removed;

  tell("checks", 0.9);
  const int ns = static_cast<int>(skin.V.rows()), no = static_cast<int>(offset->outer.V.rows());
  DropUnusedVertices(ns + no, &*tg);
  absl::StatusOr<AuraMesh> aura =
      CheckedAura(skin, offset->outer, tree, *std::move(tg), options, &rep);
  if (!aura.ok()) return aura.status();
  rep.outer_vertices = no;
  rep.outer_faces = static_cast<int>(offset->outer.F.rows());
  rep.steiner_points = static_cast<int>(aura->V.rows()) - ns - no;
  rep.seconds_total = Since(start);
  tell("done", 1.0);
  if (report) *report = rep;
  return aura;
}

}  // namespace aura
