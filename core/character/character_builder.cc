#include "core/character/character_builder.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/aura/aura_prune.h"
#include "core/aura/aura_weights.h"
#include "core/aura/body_parts.h"
#include "core/aura/pose_sampler.h"
#include "core/aura/template_aura.h"
#include "core/geometry/tetrahedron.h"

namespace aura {
namespace {

// Poses sampled to size the bounding cylinders (body_parts.h); a different seed is used by the
// tests that check containment, so the cylinders are not only fitted to what they are tested on.
constexpr int kCylinderPoses = 96;
constexpr uint32_t kCylinderPoseSeed = 20180416;

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Report(const ProgressFn& progress, std::string_view message) {
  if (progress) progress(message);
}

// Fills weights, parts (unless given) and cylinders of a character whose aura.V is set.
absl::Status CompleteAura(CharacterModel* m, const std::vector<uint8_t>* vertex_part,
                          const std::vector<uint8_t>* tet_part, CharacterBuildTimes* times) {
  auto start = std::chrono::steady_clock::now();
  absl::StatusOr<SkinWeights> weights =
      ComputeAuraWeights(m->aura.V, m->aura.T, m->aura.num_skin_vertices, m->body.weights);
  if (!weights.ok()) return weights.status();
  m->aura.weights = *std::move(weights);
  times->weights_s = SecondsSince(start);
  start = std::chrono::steady_clock::now();
  // Members take the template's part split so that a (tet, barycentric) point belongs to the
  // same part in every character of the family.
  m->aura.vertex_part = vertex_part ? *vertex_part : VertexParts(m->aura.weights);
  m->aura.tet_part = tet_part ? *tet_part : TetParts(m->aura.T, m->aura.vertex_part);
  m->cylinders = ComputePartCylinders(
      m->body.skeleton, m->aura,
      SamplePlausiblePoses(m->body.skeleton, kCylinderPoses, kCylinderPoseSeed));
  times->parts_s = SecondsSince(start);
  return absl::OkStatus();
}

// `status` with `context` ("template aura of X") before its message.
absl::Status WithContext(const absl::Status& status, const std::string& context) {
  return absl::Status(status.code(), absl::StrCat(context, ": ", status.message()));
}

// The ARAP factorisation on a template aura, shared by every member's build.
absl::StatusOr<std::shared_ptr<const ArapFitter>> SharedFitter(const AuraMesh& aura) {
  absl::StatusOr<ArapFitter> fitter = ArapFitter::Create(aura);
  if (!fitter.ok()) return fitter.status();
  return std::make_shared<const ArapFitter>(*std::move(fitter));
}

// The template character's weights, parts and cylinders, and the ARAP factorisation on its
// aura (set in out->model).
absl::Status CompleteTemplate(FamilyTemplate* out, CharacterBuildTimes* times) {
  const std::string context = absl::StrCat("template aura of ", out->model.body.name);
  if (absl::Status s = CompleteAura(&out->model, nullptr, nullptr, times); !s.ok()) {
    return WithContext(s, context);
  }
  absl::StatusOr<std::shared_ptr<const ArapFitter>> fitter = SharedFitter(out->model.aura);
  if (!fitter.ok()) return WithContext(fitter.status(), context);
  out->fitter = *std::move(fitter);
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::shared_ptr<const FamilyTemplate>> BuildFamilyTemplate(
    std::string family, Body template_body, const AuraOptions& options,
    const ProgressFn& progress) {
  if (absl::Status s = options.Validate(); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("aura options: ", s.message()));
  }
  const auto start = std::chrono::steady_clock::now();
  auto out = std::make_shared<FamilyTemplate>();
  out->family = std::move(family);
  CharacterModel& m = out->model;
  m.body = std::move(template_body);
  m.family = out->family;
  m.aura_offset_m = options.offset_m;
  // Stage messages only when the stage changes, not for every fraction reported.
  std::string last_stage;
  absl::StatusOr<AuraMesh> aura =
      BuildTemplateAura(m.body.skin, options, [&](std::string_view stage, double) {
        if (stage == last_stage) return;
        last_stage = std::string(stage);
        Report(progress, absl::StrCat("template aura: ", std::string(stage)));
      });
  if (!aura.ok()) {
    return WithContext(aura.status(), absl::StrCat("template aura of ", m.body.name));
  }
  m.aura = *std::move(aura);
  Report(progress, absl::StrFormat("template aura: %d vertices, %d tetrahedra",
                                   m.aura.NumVertices(), m.aura.NumTets()));
  CharacterBuildTimes times;
  if (absl::Status s = CompleteTemplate(out.get(), &times); !s.ok()) return s;
  Report(progress, absl::StrFormat("template aura: weights %.2f s, parts and cylinders %.2f s",
                                   times.weights_s, times.parts_s));
  out->min_tet_volume_m3 = options.min_tet_volume_m3;
  out->build_seconds = SecondsSince(start);
  m.build_seconds = out->build_seconds;
  return std::shared_ptr<const FamilyTemplate>(std::move(out));
}

absl::StatusOr<std::shared_ptr<const FamilyTemplate>> FamilyTemplateFromModel(
    const CharacterModel& template_model) {
  auto out = std::make_shared<FamilyTemplate>();
  out->family = template_model.family;
  out->model = template_model;
  absl::StatusOr<std::shared_ptr<const ArapFitter>> fitter = SharedFitter(out->model.aura);
  if (!fitter.ok()) {
    return WithContext(fitter.status(),
                       absl::StrCat("template aura of ", template_model.body.name));
  }
  out->fitter = *std::move(fitter);
  out->build_seconds = template_model.build_seconds;
  return std::shared_ptr<const FamilyTemplate>(std::move(out));
}

absl::StatusOr<std::shared_ptr<const FamilyTemplate>> WithoutTemplateTets(
    const FamilyTemplate& family, const std::vector<int>& tets, std::vector<int>* source_rows) {
  const auto start = std::chrono::steady_clock::now();
  auto out = std::make_shared<FamilyTemplate>();
  out->family = family.family;
  out->min_tet_volume_m3 = family.min_tet_volume_m3;
  out->model.body = family.model.body;
  out->model.family = family.model.family;
  out->model.aura_offset_m = family.model.aura_offset_m;
  out->model.aura = WithoutTets(family.model.aura, tets, source_rows);
  CharacterBuildTimes times;
  if (absl::Status s = CompleteTemplate(out.get(), &times); !s.ok()) return s;
  out->build_seconds = family.build_seconds + SecondsSince(start);
  out->model.build_seconds = out->build_seconds;
  return std::shared_ptr<const FamilyTemplate>(std::move(out));
}

absl::StatusOr<CharacterModel> BuildCharacterModel(const FamilyTemplate& family, Body body,
                                                   CharacterBuildTimes* times_out,
                                                   MemberAuraFit* fit,
                                                   const MemberAuraFit* kept_fit) {
  const auto start = std::chrono::steady_clock::now();
  const CharacterModel& tmpl = family.model;
  if (body.skin.V.rows() != tmpl.body.skin.V.rows() || body.skin.F != tmpl.body.skin.F) {
    return absl::FailedPreconditionError(absl::StrCat(
        body.name, ": skin topology differs from the family template ", tmpl.body.name, " (",
        body.skin.V.rows(), " vs ", tmpl.body.skin.V.rows(), " vertices, ", body.skin.F.rows(),
        " vs ", tmpl.body.skin.F.rows(), " triangles, or different triangle lists)"));
  }
  CharacterModel m;
  m.body = std::move(body);
  m.family = family.family;
  m.aura_offset_m = tmpl.aura_offset_m;
  m.aura.T = tmpl.aura.T;
  m.aura.num_skin_vertices = tmpl.aura.num_skin_vertices;
  m.aura.outer_faces = tmpl.aura.outer_faces;
  m.aura.pruned_tets = tmpl.aura.pruned_tets;
  // Eq. (10) normalises by distances measured on the template, so that the same
  // (tet, barycentric) point has the same weight in every character.
  m.aura.rest_signed_distance = tmpl.aura.rest_signed_distance;

  CharacterBuildTimes times;
  auto fit_start = std::chrono::steady_clock::now();
  if (fit) *fit = MemberAuraFit{};
  double kept_seconds = 0;
  ArapOptions arap;
  arap.min_tet_volume_m3 = family.min_tet_volume_m3;
  ArapReport report;
  absl::Status fitted;
  if (kept_fit && kept_fit->V.size() > 0) {
    const Vertices& kept = kept_fit->V;
    if (kept.rows() != tmpl.aura.NumVertices() || kept.cols() != 3 ||
        kept.topRows(m.aura.num_skin_vertices) != m.body.skin.V) {
      return absl::InvalidArgumentError(absl::StrCat(
          m.body.name, ": the aura fit to keep has ", kept.rows(), " rows, not the ",
          tmpl.aura.NumVertices(), " of the template aura with this body's skin first"));
    }
    m.aura.V = kept;
    kept_seconds = kept_fit->seconds;
    if (MinSignedVolume(kept, m.aura.T) <= family.min_tet_volume_m3) {
      fitted = family.fitter->Repair(arap, &m.aura.V, &report);
    }
  } else {
    fitted = family.fitter->Fit(m.body.skin.V, arap, &m.aura.V, &report);
  }
  if (!fitted.ok()) {
    if (fit) {
      fit->V = std::move(m.aura.V);
      fit->bad_tets = std::move(report.bad_tets);
      fit->seconds = kept_seconds + SecondsSince(fit_start);
    }
    return absl::InternalError(absl::StrCat(m.body.name, ": aura fit failed: ", fitted.message()));
  }
  times.aura_fit_s = kept_seconds + SecondsSince(fit_start);
  if (fit) fit->V = m.aura.V, fit->seconds = times.aura_fit_s;
  if (absl::Status s = CompleteAura(&m, &tmpl.aura.vertex_part, &tmpl.aura.tet_part, &times);
      !s.ok()) {
    return WithContext(s, m.body.name);
  }
  times.total_s = kept_seconds + SecondsSince(start);
  m.build_seconds = times.total_s;
  if (times_out) *times_out = times;
  return m;
}

}  // namespace aura
