// Options of the template aura build (template_aura.h). Validate once with Validate().
#pragma once

#include <string>

#include "absl/status/status.h"

#include "core/aura/crease_layer.h"

namespace aura {

struct AuraOptions {
  // Offset distance d of the outer boundary from the skin, metres (paper section 4).
  // 0.12 m: a hand resting on a partner's shoulder puts the palm ~0.02-0.05 m above the
  // skin and the wrist/forearm ~0.06-0.10 m above it, so the shell must be >= 0.10 m to hold
  // the whole contact and the last few centimetres of a near-contact approach; at 0.15 m and
  // beyond the shells of the arm and the torso (or the two thighs) of one character fuse and
  // distant parts of two people start to "interact" while merely standing close. 0.12 m
  // keeps the hand-on-shoulder case inside with margin and stays thin elsewhere.
  double offset_m = 0.12;
  // Spacing of the signed distance grid, metres. The iso-surface at d is smooth (curvature
  // radius >= d except in the crotch/armpit creases), so 0.015 m resolves it well while the
  // grid stays under ~1M samples for a 1.8 m body.
  double grid_spacing_m = 0.015;
  // Target edge length of the remeshed outer surface, metres. The inner boundary is the skin
  // (fixed resolution: a 6.8k-vertex skin alone forces ~14k tets); the outer one is ours.
  // 0.07 m (~1150 outer vertices on the built-in body) lands the template near 31k tets
  // (paper: 22,821); 0.045 m gave 67k with the same quality switches.
  double outer_edge_length_m = 0.07;
  // Isotropic remeshing iterations for the outer surface.
  int remesh_iterations = 6;
  // TetGen quality switches: -q<radius_edge>/<min_dihedral>. TetGen may only add interior
  // Steiner points (-Y keeps both surfaces exactly), so these are targets, not guarantees:
  // tets fanned from the fine skin to the coarse outer surface keep radius-edge ~3-4 whatever
  // we ask. The dihedral bound is what drives the Steiner count (8 deg: 38k tets, 5 deg: 31k);
  // 5 deg keeps barycentric lookups well conditioned (measured minimum ~5 deg).
  double tetgen_radius_edge = 4.0;
  double tetgen_min_dihedral_deg = 5;
  // Acceptance checks on the result: every tet's signed volume above this (m^3) and its
  // minimum dihedral angle above this (degrees), so barycentric lookups stay well posed.
  double min_tet_volume_m3 = 1e-10;
  double min_dihedral_deg = 2.0;
  // Tets with all four vertices on the skin (the ARAP fit pins every skin vertex, so it
  // cannot move them; crease_layer.h). Up to crease_rounds extra TetGen runs: the first with
  // a crease layer of free points off the skin where TetGen bridged a crease, later ones
  // adding the centroids of what remains; 2-3 flips remove the rest. With
  // allow_all_skin_tets false the build fails if any is left.
  int crease_rounds = 3;
  CreaseLayerOptions crease;
  bool allow_all_skin_tets = false;
  // Split every chord, an edge between two skin vertices that is no skin edge (crease_layer.h),
  // so that every tet's skin vertices lie on one skin face. Real meshes whose creases slide
  // between members (toes) need it; it adds a free vertex per chord.
  bool split_skin_chords = false;
  // TetGen program; empty: look up "tetgen" on PATH.
  std::string tetgen_program;

  // OK if usable, else INVALID_ARGUMENT naming the field to fix.
  absl::Status Validate() const;
};

}  // namespace aura
