// Building the members of a family from real meshes (aura-build family), removing from the
// template aura the tets in narrow skin gaps that no single connectivity can carry to every
// member (aura_prune.h).
//
// Round by round: every member is built against the template; if some member's aura fit leaves
// bad tets, and all of them touch narrow gaps (a vertex within max_skin_distance_m of the skin
// at rest), tets are removed for them (TetsToPruneFor: the bad ones that hold no skin face, and
// instead of a bad skin-face tet the tets around its free apex that hold none, so that the
// skin stays covered), within max_pruned_fraction of the template's tets. Then every member is
// built again from its aura fit of the round before, kept where it holds and untangled where it
// still folds (ArapFitter::Repair), never fitted anew (a new fit of the pruned mesh would fold
// other tets next to the removed ones, and pruning those would cascade). Anything else is the
// fit's own error, unchanged.
#pragma once

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/character/cast_builder.h"

namespace aura {

struct GapPruningOptions {
  int max_rounds = 8;
  // A tet to remove must touch a gap: one of its vertices at most this far from the skin at
  // rest (the gaps between toes and between the lips are 1-4 mm wide). A bad tet away from the
  // skin means the members differ too much, and the build fails.
  double max_skin_distance_m = 0.005;
  // At most this fraction of the template's tets may go (the MakeHuman woman against the man:
  // 0.49%).
  double max_pruned_fraction = 0.03;
};

struct GapPruningReport {
  int rounds = 0;              // pruning rounds run (0: every member fitted at once)
  int pruned_tets = 0;         // tets removed from the template aura in all
  Eigen::AlignedBox3d region;  // rest positions of the removed tets (empty if none)
};

// Builds `members` (template excluded) against `family`. Returns the family that was finally
// used (the template pruned, or `family` itself) with every member, or the first error.
absl::StatusOr<BuiltFamily> BuildFamilyPruningGaps(std::shared_ptr<const FamilyTemplate> family,
                                                   std::vector<Body> members,
                                                   const GapPruningOptions& options = {},
                                                   const ProgressFn& progress = nullptr,
                                                   GapPruningReport* report = nullptr);

}  // namespace aura
