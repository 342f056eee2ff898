// The template aura mesh (paper section 4): tetrahedralise the space between the template
// skin and its offset surface at distance d.
//   1. signed distance grid of the skin (negative inside);
//   2. iso-surface {distance == d} (marching tetrahedra, watertight);
//   3. isotropic remesh of it to AuraOptions::outer_edge_length_m, projected back onto the
//      grid's iso-surface by Newton steps on the trilinear interpolant;
//   4. TetGen (the program) on the PLC {skin, outer surface} with a hole point inside the
//      body, boundary preserved (-Y) and a quality bound (-q);
//      if that mesh has tets with all four vertices on the skin (the ARAP fit could not move
//      them), again with a crease layer of free points off the skin there, then with the
//      centroids of what remains, and 2-3 flips for the last few (crease_layer.h); with
//      AuraOptions::split_skin_chords, every edge between two skin vertices that is no skin
//      edge split too;
//   5. checks: skin rows unchanged and first, no Steiner point on either surface, inner
//      boundary == skin triangles, every tet positive above a volume bound and above a
//      minimum dihedral angle, no all-skin tet.
// Skinning data (weights, parts) is attached afterwards by AttachAuraSkinning (aura_weights.h).
#pragma once

#include <functional>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/aura/aura_mesh.h"
#include "core/aura/aura_options.h"

namespace aura {

// Called at the start of each stage with its name and the overall fraction done in [0, 1].
using ProgressCallback = std::function<void(std::string_view stage, double fraction)>;

struct AuraBuildReport {
  int outer_vertices = 0, outer_faces = 0, steiner_points = 0;
  // Tets with all four vertices on the skin (crease_layer.h): in TetGen's first mesh, after
  // the crease rounds, and at the end (0 unless AuraOptions::allow_all_skin_tets).
  int all_skin_tets_initial = 0, all_skin_tets_after_tetgen = 0, all_skin_tets_remaining = 0;
  int crease_points = 0;    // crease layer points given to TetGen (-i)
  int centroid_points = 0;  // centroids of all-skin tets added in later rounds
  int crease_tetgen_runs = 0;  // TetGen runs after the first one that succeeded
  int crease_tetgen_failures = 0;  // ... and that failed (the previous mesh was kept)
  int all_skin_flips = 0;   // 2-3 flips that removed the last all-skin tets
  int all_skin_star_points = 0;  // free vertices inserted (with their star) for the rest
  int skin_chords_split = 0;     // AuraOptions::split_skin_chords: chords split (one vertex each)
  TetMeshQuality quality;
  double seconds_grid = 0, seconds_iso = 0, seconds_remesh = 0, seconds_tetgen = 0;
  double seconds_total = 0;
};

// skin: closed, outward-oriented 2-manifold, metres, character (rest) frame. Returns V, T,
// num_skin_vertices, outer_faces and rest_signed_distance filled (weights and parts empty).
// INVALID_ARGUMENT for a bad skin or options, NOT_FOUND when the tetgen program is missing,
// INTERNAL when a stage fails (tetgen failing, boundary changed, quality bound not met), each
// with the reason.
absl::StatusOr<AuraMesh> BuildTemplateAura(const TriMesh& skin, const AuraOptions& options,
                                           const ProgressCallback& progress = {},
                                           AuraBuildReport* report = nullptr);

}  // namespace aura
