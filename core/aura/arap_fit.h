// Per-character aura mesh (paper section 4): the template aura deformed to a character by
// as-rigid-as-possible volumetric deformation [Chao et al. 2010; Sorkine & Alexa 2007] with
// the inner boundary pinned to the character's skin. Energy, one rotation R_t per tet:
//   E(x) = sum_t w_t vol_t || F_t(x) - R_t ||_F^2,   F_t = deformation gradient (P1),
// minimised by local (polar decomposition) / global (one prefactored sparse solve) steps.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/aura/aura_mesh.h"
#include "core/aura/tet_fem.h"

namespace aura {

struct ArapOptions {
  int max_iterations = 60;
  // Converged when no vertex moves more than this between two iterations, metres.
  double tolerance_m = 2e-5;
  // Acceptance: every tet's signed volume must exceed this, m^3.
  double min_tet_volume_m3 = 1e-10;
  // Fallback when tets end up below the bound (or below 5% of their rest volume): first a
  // local untangling of the free vertices around them (Untangle below); if tets are still
  // below the bound, up to this many rounds of stiffening the offending tets (and their
  // neighbours) 10x, refactoring, iterating again and untangling again.
  int max_repair_rounds = 4;
  // Gauss-Seidel sweeps of the local untangling per repair attempt.
  int untangle_sweeps = 30;
  // Last fallback, when tets are still below the bound: all free vertices within this many
  // vertex rings of the bad tets untangled together (tet_untangle.h); 0 turns it off.
  int global_untangle_rings = 3;
  // ... unless that region holds more than this fraction of the free vertices: folds that
  // large mean skins too far apart for any untangling (and it would take minutes).
  double max_global_untangle_fraction = 0.25;
};

struct ArapReport {
  int iterations = 0;     // local/global iterations over all rounds
  int repair_rounds = 0;  // stiffening rounds used
  int untangled_vertices = 0;  // free vertices the local untangling moved
  int globally_untangled_vertices = 0;  // free vertices given to the global untangling
  double min_signed_volume_m3 = 0;
  double last_step_m = 0;  // max vertex move of the last iteration
  double seconds = 0;
  // When the fit fails: the tets left at or below the volume bound (rows of the template's T).
  std::vector<int> bad_tets;
};

// Built once from the template aura (factorises the pinned stiffness matrix), then fits any
// number of characters of the same family. Const and therefore safe to share between threads;
// Fit allocates its own buffers.
class ArapFitter {
 public:
  // template_aura: V (rest, character frame), T positive, num_skin_vertices pinned rows.
  // INVALID_ARGUMENT for a bad mesh, INTERNAL when the pinned system cannot be factorised.
  static absl::StatusOr<ArapFitter> Create(const AuraMesh& template_aura);

  // character_skin: num_skin_vertices x 3, metres, the character's rest frame, same vertex
  // order as the template skin. out: #V x 3, rows [0, num_skin) == character_skin exactly.
  // FAILED_PRECONDITION saying why when the fit has inverted/degenerate tets after the
  // fallbacks (*out and *report are filled all the same); INVALID_ARGUMENT for a skin of the
  // wrong size.
  absl::Status Fit(const Vertices& character_skin, const ArapOptions& options, Vertices* out,
                   ArapReport* report = nullptr) const;

  // Continues a fit from *x (#V x 3, its skin rows kept as they are), e.g. a fit of the same
  // skin made before tets were removed from the template, rows renumbered: only the untangling
  // fallbacks run, on the tets at or below the volume bound (no ARAP iterations, which would
  // undo the fit, and no stiffening). Returns and reports as Fit.
  absl::Status Repair(const ArapOptions& options, Vertices* x, ArapReport* report = nullptr) const;

  int num_vertices() const { return static_cast<int>(rest_.rows()); }
  int num_skin_vertices() const { return num_fixed_; }

 private:
  ArapFitter() = default;
  // After the ARAP iterations (counted in rep): the fallbacks, the report (to *report) and the
  // failure message. A `repair` works on the folded tets only and does not stiffen.
  absl::Status Finish(const ArapOptions& options, bool repair,
                      std::chrono::steady_clock::time_point start, Vertices* x, ArapReport rep,
                      ArapReport* report) const;
  // Runs local/global iterations from *x with the factor `solver` of K_ff (weighted by w).
  int Iterate(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& solver,
              const Eigen::SparseMatrix<double>& K_fs, const Eigen::VectorXd& w,
              const ArapOptions& options, int max_iterations, Vertices* x,
              double* last_step) const;
  Eigen::SparseMatrix<double> FreeBlock(const Eigen::VectorXd& w,
                                        Eigen::SparseMatrix<double>* K_fs) const;
  // Local untangling: Gauss-Seidel over the free vertices of the tets in `bad` and their
  // free neighbours; each is moved (never a skin vertex) to maximise the minimum over its
  // one-ring of vol_t / rest vol_t, which is linear in its position, by Newton steps on a
  // soft minimum, a move being kept only if the true minimum improves. Returns the number
  // of vertices moved.
  int Untangle(const std::vector<int>& bad, int sweeps, Vertices* x) const;
  // The free vertices within `rings` vertex rings of `tets`, sorted.
  std::vector<int> FreeVerticesAround(const std::vector<int>& tets, int rings) const;

  Vertices rest_;
  Tetrahedra T_;
  int num_fixed_ = 0;
  TetGradients grads_;
  Eigen::SparseMatrix<double> K_fs_;  // unit-weight coupling free <- fixed
  std::vector<std::vector<int>> vertex_tets_;  // tets around each vertex
  std::shared_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> solver_;
};

// One-shot convenience: ArapFitter::Create(template_aura), then Fit(...); fails as those do
// (FAILED_PRECONDITION if the result would hold an inverted or degenerate tet).
absl::StatusOr<Vertices> FitAuraToSkin(const AuraMesh& template_aura,
                                       const Vertices& character_skin,
                                       const ArapOptions& options = {});

}  // namespace aura
