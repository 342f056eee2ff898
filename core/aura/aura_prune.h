// Removing tets from a family's template aura mesh.
//
// A family built from real meshes (MakeHuman) has narrow gaps between parts of one skin: toes
// 1-4 mm apart, the lips, the thighs at the crotch. The template aura fills each gap with tets
// that span it, and where a member's skin arranges the gap differently (the MakeHuman woman's
// toes: vertex pairs 1-4 mm apart in one skin are up to 16 mm apart in the other) no placement
// of the free vertices keeps those tets positive, whatever the fit. The family build
// (family_fit.h) therefore drops tets there, from the template and so from every member alike:
// the members still correspond tet by tet. It drops tets off the skin rather than on it, so
// that every skin triangle still bounds its tet and the inner boundary stays the whole skin;
// the hollows left inside the gaps carry no interaction points (a partner's skin hardly enters
// the space between two toes).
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

// The tets to remove for `bad` (tets a member's fit left folded), chosen to keep the skin
// covered. A bad tet that holds no skin face goes. One that holds a skin face stays if it can:
// the tets around its free apex that hold no skin face go instead, so that the apex, held then
// only by skin-face tets, can be moved to open it (ArapFitter::Repair); it goes itself only
// when its apex is a skin vertex or has nothing left to give up. `skin`: the aura's skin (its
// faces name the skin-face tets). Sorted, no repeats; *on_skin_faces (if given) receives how
// many of `bad` hold a skin face.
std::vector<int> TetsToPruneFor(const AuraMesh& aura, const TriMesh& skin,
                                const std::vector<int>& bad, int* on_skin_faces = nullptr);

}  // namespace aura
