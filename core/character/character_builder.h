// The offline stage (paper section 4): from bodies to character models. A family is one
// template body with its template aura mesh; every member's aura is the template's deformed to
// the member's skin, so all members correspond vertex by vertex.
#pragma once

#include <functional>
#include <memory>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/aura/arap_fit.h"
#include "core/aura/aura_options.h"
#include "core/character/character_model.h"

namespace aura {

// Progress messages for a person watching a long build ("template aura: tetgen ...").
using ProgressFn = std::function<void(std::string_view)>;

// Seconds spent in each step of one character's build.
struct CharacterBuildTimes {
  double aura_fit_s = 0;   // ARAP deformation of the template aura
  double weights_s = 0;    // biharmonic aura weights
  double parts_s = 0;      // body parts and bounding cylinders
  double total_s = 0;
};

// Immutable once built; shared by every member's build (possibly from several threads).
struct FamilyTemplate {
  std::string family;
  CharacterModel model;                       // the template character itself
  std::shared_ptr<const ArapFitter> fitter;   // factorised on the template aura
  // Every member's tets must keep a signed volume above this (AuraOptions::min_tet_volume_m3).
  double min_tet_volume_m3 = AuraOptions{}.min_tet_volume_m3;
  double build_seconds = 0;                   // template aura + its weights and parts
};

// Builds the template aura mesh around `template_body` and the template character.
absl::StatusOr<std::shared_ptr<const FamilyTemplate>> BuildFamilyTemplate(
    std::string family, Body template_body, const AuraOptions& options,
    const ProgressFn& progress = nullptr);

// The family of an already built template character (e.g. loaded from its asset file): only
// the ARAP factorisation is redone, so new members can be built without rebuilding the aura.
// Fails (with the template's name) when the aura cannot be factorised.
absl::StatusOr<std::shared_ptr<const FamilyTemplate>> FamilyTemplateFromModel(
    const CharacterModel& template_model);

// A member's aura fit, as the family build carries it from one pruning round to the next
// (family_fit.h).
struct MemberAuraFit {
  Vertices V;                 // the fitted aura vertices (#V x 3), also when the fit failed
  std::vector<int> bad_tets;  // when it failed: the tets it left at or below the volume bound
  double seconds = 0;         // the fit's time
};

// Builds one member: `body` must share the template's skin topology (same vertex count and
// triangles) and skeleton; errors say what differs. *fit (if given) receives the aura fit,
// failed or not. `kept_fit` (if given and its V not empty) is a fit of the same body made
// before tets were pruned from the template, V renumbered to the pruned aura, and no new fit
// is made (a new fit would fold other tets next to the removed ones): when it keeps every tet
// above the volume bound it is the member's aura as it is, otherwise it is untangled from
// there (ArapFitter::Repair); its seconds count as the fit's.
absl::StatusOr<CharacterModel> BuildCharacterModel(const FamilyTemplate& family, Body body,
                                                   CharacterBuildTimes* times = nullptr,
                                                   MemberAuraFit* fit = nullptr,
                                                   const MemberAuraFit* kept_fit = nullptr);

// The family with `tets` (rows of the template aura's T) removed from its template aura
// (aura_prune.h): the template character's weights, parts and cylinders are computed again on
// the pruned mesh, and the ARAP factorisation redone. *source_rows (if given) receives, per
// vertex of the pruned aura, its row in the family's aura.
absl::StatusOr<std::shared_ptr<const FamilyTemplate>> WithoutTemplateTets(
    const FamilyTemplate& family, const std::vector<int>& tets,
    std::vector<int>* source_rows = nullptr);

}  // namespace aura
