// Removing tets from a family's template aura mesh.
//
// A family built from real meshes (MakeHuman) has narrow gaps between parts of one skin: toes
// 1-4 mm apart, the lips, the thighs at the crotch. The template aura fills each gap with tets
// that span it, and where a member's skin arranges the gap differently (the MakeHuman woman's
// toes: vertex pairs 1-4 mm apart in one skin are up to 16 mm apart in the other) no placement
// of the free vertices keeps those tets positive, whatever the fit. The family build
// (family_fit.h) therefore drops the tets that no member could keep, from the template and so
// from every member alike: the members still correspond tet by tet, and the gaps carry no
// interaction points (a partner's skin hardly enters the space between two toes).
//
// Units: metres.
#pragma once

#include <vector>

#include "core/aura/aura_mesh.h"

namespace aura {

// `aura` without the tets listed in `tets` (rows of aura.T; repeats allowed): free vertices
// that no remaining tet uses go too (the rest keep their order), skin rows all stay.
// rest_signed_distance and outer_faces follow the new numbering (outer faces of a dropped
// vertex go); weights and parts are cleared, to be computed again on the new mesh.
// pruned_tets grows by the number of tets removed. *source_rows (if given) receives, for every
// vertex of the result, its row in `aura`, so positions fitted on `aura` can follow.
AuraMesh WithoutTets(const AuraMesh& aura, const std::vector<int>& tets,
                     std::vector<int>* source_rows = nullptr);

}  // namespace aura
