#include "core/aura/aura_options.h"

namespace aura {

std::string AuraOptions::IsValid() const {
  if (!(offset_m > 0 && offset_m < 1)) return "offset_m must be in (0, 1) metres";
  if (!(grid_spacing_m > 0 && grid_spacing_m <= offset_m / 3))
    return "grid_spacing_m must be positive and at most offset_m / 3 to resolve the shell";
  if (!(outer_edge_length_m > 0)) return "outer_edge_length_m must be positive";
  if (remesh_iterations < 0) return "remesh_iterations must be >= 0";
  if (!(tetgen_radius_edge >= 1.0)) return "tetgen_radius_edge must be >= 1 (TetGen -q)";
  if (!(tetgen_min_dihedral_deg >= 0 && tetgen_min_dihedral_deg < 30))
    return "tetgen_min_dihedral_deg must be in [0, 30)";
  if (!(min_tet_volume_m3 >= 0)) return "min_tet_volume_m3 must be >= 0";
  if (crease_rounds < 0) return "crease_rounds must be >= 0";
  if (!(crease.gap_fraction > 0 && crease.gap_fraction < 0.5))
    return "crease.gap_fraction must be in (0, 0.5) (points of the two sheets must not meet)";
  if (!(crease.edge_fraction > 0 && crease.edge_fraction <= 1))
    return "crease.edge_fraction must be in (0, 1]";
  if (!(crease.clearance_fraction >= 0 && crease.clearance_fraction < 1))
    return "crease.clearance_fraction must be in [0, 1)";
  if (!(crease.merge_fraction >= 0 && crease.merge_fraction <= 4))
    return "crease.merge_fraction must be in [0, 4]";
  return "";
}

}  // namespace aura
