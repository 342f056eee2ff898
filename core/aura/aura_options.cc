#include "core/aura/aura_options.h"

namespace aura {

absl::Status AuraOptions::Validate() const {
  const auto invalid = [](const char* what) { return absl::InvalidArgumentError(what); };
  if (!(offset_m > 0 && offset_m < 1)) return invalid("offset_m must be in (0, 1) metres");
  if (!(grid_spacing_m > 0 && grid_spacing_m <= offset_m / 3))
    return invalid("grid_spacing_m must be positive and at most offset_m / 3 to resolve the shell");
  if (!(outer_edge_length_m > 0)) return invalid("outer_edge_length_m must be positive");
  if (remesh_iterations < 0) return invalid("remesh_iterations must be >= 0");
  if (!(tetgen_radius_edge >= 1.0)) return invalid("tetgen_radius_edge must be >= 1 (TetGen -q)");
  if (!(tetgen_min_dihedral_deg >= 0 && tetgen_min_dihedral_deg < 30))
    return invalid("tetgen_min_dihedral_deg must be in [0, 30)");
  if (!(min_tet_volume_m3 >= 0)) return invalid("min_tet_volume_m3 must be >= 0");
  if (crease_rounds < 0) return invalid("crease_rounds must be >= 0");
  if (!(crease.gap_fraction > 0 && crease.gap_fraction < 0.5))
    return invalid(
        "crease.gap_fraction must be in (0, 0.5) (points of the two sheets must not meet)");
  if (!(crease.edge_fraction > 0 && crease.edge_fraction <= 1))
    return invalid("crease.edge_fraction must be in (0, 1]");
  if (!(crease.clearance_fraction >= 0 && crease.clearance_fraction < 1))
    return invalid("crease.clearance_fraction must be in [0, 1)");
  if (!(crease.merge_fraction >= 0 && crease.merge_fraction <= 4))
    return invalid("crease.merge_fraction must be in [0, 4]");
  return absl::OkStatus();
}

}  // namespace aura
