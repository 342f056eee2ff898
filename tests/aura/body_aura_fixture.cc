#include "tests/aura/body_aura_fixture.h"

#include <chrono>
#include <cstdio>
#include <exception>

#include "core/aura/aura_mesh.h"
#include "core/geometry/self_intersection.h"

namespace aura::testing {
namespace {

double Seconds(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

BodyAuraFixture* Build() {
  auto* f = new BodyAuraFixture;
  auto t = std::chrono::steady_clock::now();
  f->model = std::make_unique<BodyModel>(BodyModel::Build());
  std::printf("body model: %.2fs\n", Seconds(t));
  const Body& body = f->model->Template();
  t = std::chrono::steady_clock::now();
  absl::StatusOr<AuraMesh> aura = BuildTemplateAura(body.skin, AuraOptions{}, {}, &f->report);
  absl::Status skinned = aura.status();
  if (aura.ok()) {
    f->aura = *std::move(aura);
    skinned = AttachAuraSkinning(body.weights, &f->aura, &f->weights_report);
  }
  if (!skinned.ok()) {
    f->error = std::string(skinned.message());
    std::printf("template aura failed: %s\n", f->error.c_str());
    return f;
  }
  f->build_seconds = Seconds(t);
  const AuraBuildReport& r = f->report;
  std::printf(
      "template aura: skin %d v / %d f, outer %d v, %d interior vertices (%d crease + %d "
      "centroid points given), %d tets; all-skin tets %d -> %d after %d crease runs -> %d "
      "after %d flips + %d star points; min vol %.3g m^3, min dihedral %.2f deg, max radius-edge %.2f; grid "
      "%.2fs iso %.2fs remesh %.2fs tetgen %.2fs, geometry %.2fs, +weights %.2fs, total %.2fs\n",
      f->aura.num_skin_vertices, static_cast<int>(body.skin.F.rows()), r.outer_vertices,
      r.steiner_points, r.crease_points, r.centroid_points, f->aura.NumTets(),
      r.all_skin_tets_initial, r.all_skin_tets_after_tetgen, r.crease_tetgen_runs,
      r.all_skin_tets_remaining, r.all_skin_flips, r.all_skin_star_points, r.quality.min_signed_volume_m3,
      r.quality.min_dihedral_deg, r.quality.max_radius_edge_ratio, r.seconds_grid,
      r.seconds_iso, r.seconds_remesh, r.seconds_tetgen, r.seconds_total,
      f->weights_report.seconds, f->build_seconds);
  absl::StatusOr<ArapFitter> fitter = ArapFitter::Create(f->aura);
  if (!fitter.ok()) {
    f->error = std::string(fitter.status().message());
    std::printf("template aura cannot be fitted: %s\n", f->error.c_str());
    return f;
  }
  f->fitter = std::make_unique<ArapFitter>(*std::move(fitter));
  for (const BodyShape& shape : BuiltInCast()) {
    FittedMember m;
    m.shape = shape;
    m.body = f->model->MakeBody(shape);
    m.aura = f->aura;
    m.error = std::string(f->fitter->Fit(m.body.skin.V, {}, &m.aura.V, &m.fit).message());
    if (m.error.empty())
      m.aura.weights =
          ComputeAuraWeights(m.aura.V, m.aura.T, m.aura.num_skin_vertices, m.body.weights).value();
    const TetMeshQuality q = MeasureTetMesh(m.aura.V, m.aura.T);
    m.min_dihedral_deg = q.min_dihedral_deg;
    std::printf("%-14s fit %.3fs, %3d iterations, %d repair rounds, %d untangled, min vol %.3g m^3, min "
                "dihedral %.2f deg, %d skin self-intersections%s%s\n",
                shape.name.c_str(), m.fit.seconds, m.fit.iterations, m.fit.repair_rounds,
                m.fit.untangled_vertices, q.min_signed_volume_m3, q.min_dihedral_deg, m.skin_self_intersections, m.error.empty() ? "" : ": ",
                m.error.c_str());
    m.skin_self_intersections = static_cast<int>(FindSelfIntersections(m.body.skin, 100).size());
    f->members.push_back(std::move(m));
  }
  return f;
}

}  // namespace

const BodyAuraFixture& SharedBodyAura() {
  static const BodyAuraFixture* fixture = Build();
  return *fixture;
}

}  // namespace aura::testing
