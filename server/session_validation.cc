#include "server/session_validation.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "server/frame_validation.h"
#include "server/skeleton_plausibility.h"

namespace aura::server {
namespace {

absl::Status SessionError(absl::string_view field, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat("session.", field, ": ", what));
}

absl::Status ResolveCharacter(const std::string& name, absl::string_view field,
                              const CharacterRegistry& registry, CharacterModelPtr* out) {
  if (name.empty()) return SessionError(field, "no character name given");
  if (name.size() > kMaxNameBytes) {
    return SessionError(field, absl::StrCat("name of ", name.size(), " bytes is longer than ",
                                            kMaxNameBytes));
  }
  *out = registry.Find(name);
  if (*out == nullptr) {
    return absl::NotFoundError(absl::StrCat("session.", field, ": no character named \"",
                                            EchoName(name), "\" (ListCharacters gives the ",
                                            registry.size(), " loaded)"));
  }
  return absl::OkStatus();
}

absl::Status DecodeDescription(const v1::SourceSkeletonDescription& in, std::string field,
                               SourceSkeletonSpec* out) {
  const bool positions = in.rest_joint_positions_size() > 0;
  const bool lengths = in.bone_lengths_m_size() > 0;
  if (positions == lengths) {
    return SessionError(field, "set exactly one of rest_joint_positions and bone_lengths_m");
  }
  if (lengths) {
    if (in.layout() != v1::JOINT_LAYOUT_UNSPECIFIED && in.layout() != v1::CANONICAL_52) {
      return SessionError(field + ".layout",
                          absl::StrCat("bone_lengths_m are in canonical order; the layout must "
                                       "be CANONICAL_52 or unset, not ",
                                       LayoutName(in.layout())));
    }
    if (in.bone_lengths_m_size() != kNumJoints) {
      return SessionError(field + ".bone_lengths_m",
                          absl::StrCat("has ", in.bone_lengths_m_size(), " values, expected ",
                                       kNumJoints));
    }
    std::array<double, kNumJoints> l{};
    for (int j = 0; j < kNumJoints; ++j) {
      const double v = in.bone_lengths_m(j);
      if (!std::isfinite(v) || v < 0 || v > 10) {
        return SessionError(absl::StrCat(field, ".bone_lengths_m[", j, "]"),
                            absl::StrCat(v, " m is not a bone length in [0, 10] m"));
      }
      if (j == 0 && v != 0) {
        return SessionError(absl::StrCat(field, ".bone_lengths_m[0]"),
                            absl::StrCat(v, " m given for the root, which ends no bone; send 0"));
      }
      l[j] = v;
    }
    out->layout = JointLayout::kCanonical52;
    out->bone_lengths = l;
    return CheckSkeletonPlausible(*out, "session." + field);
  }
  if (!FromProto(in.layout(), &out->layout)) {
    return SessionError(field + ".layout", "rest_joint_positions need a layout");
  }
  const int expected = JointCount(out->layout);
  if (in.rest_joint_positions_size() != expected) {
    return SessionError(field + ".rest_joint_positions",
                        absl::StrCat("has ", in.rest_joint_positions_size(),
                                     " positions, the layout has ", expected));
  }
  for (int i = 0; i < expected; ++i) {
    const v1::Vec3& p = in.rest_joint_positions(i);
    for (double v : {p.x(), p.y(), p.z()}) {
      if (!std::isfinite(v) || std::abs(v) > 10) {
        return SessionError(absl::StrCat(field, ".rest_joint_positions[", i, "]"),
                            absl::StrCat(v, " is not a rest coordinate within +-10 m"));
      }
    }
    out->rest_positions.emplace_back(p.x(), p.y(), p.z());
  }
  return CheckSkeletonPlausible(*out, "session." + field);
}

absl::Status DecodeSource(const v1::SourceActor& in, std::string field,
                          const CharacterRegistry& registry, SourceActorSpec* out) {
  switch (in.source_case()) {
    case v1::SourceActor::kCharacter:
      return ResolveCharacter(in.character(), field + ".character", registry, &out->character);
    case v1::SourceActor::kSkeleton:
      out->skeleton.emplace();
      return DecodeDescription(in.skeleton(), field + ".skeleton", &*out->skeleton);
    default:
      return SessionError(field, "set `character` or `skeleton`");
  }
}

// Unset weights keep the default; the values are checked with the rest of the options.
void DecodeWeight(bool has, double value, double* out) {
  if (has) *out = value;
}

}  // namespace

std::string EchoName(std::string_view name) {
  if (name.size() <= kMaxEchoedNameBytes) return std::string(name);
  size_t cut = kMaxEchoedNameBytes;
  while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
  return std::string(name.substr(0, cut)) + "...";
}

absl::Status DecodeSession(const v1::SessionOpen& in, const CharacterRegistry& registry,
                           SessionConfig* config, StreamPolicy* policy) {
  *config = SessionConfig{};
  if (absl::Status s = DecodeSource(in.source_a(), "source_a", registry, &config->sources[0]);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = DecodeSource(in.source_b(), "source_b", registry, &config->sources[1]);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ResolveCharacter(in.target_a(), "target_a", registry, &config->targets[0]);
      !s.ok()) {
    return s;
  }
  if (absl::Status s = ResolveCharacter(in.target_b(), "target_b", registry, &config->targets[1]);
      !s.ok()) {
    return s;
  }
  const v1::EnergyWeights& w = in.weights();
  SessionOptions& options = config->options;
  DecodeWeight(w.has_interaction(), w.interaction(), &options.weights.interaction);
  DecodeWeight(w.has_direction(), w.direction(), &options.weights.direction);
  DecodeWeight(w.has_root(), w.root(), &options.weights.root);
  DecodeWeight(w.has_contact(), w.contact(), &options.weights.contact);
  DecodeWeight(w.has_joint_angle(), w.joint_angle(), &options.weights.joint_angle);
  DecodeWeight(w.has_smoothing(), w.smoothing(), &options.weights.smoothness);
  if (in.label().size() > kMaxLabelBytes) {
    return SessionError("label", absl::StrCat(in.label().size(), " bytes is longer than ",
                                              kMaxLabelBytes));
  }
  config->label = in.label();
  if (in.frame_rate_hz() != 0) {
    if (!(in.frame_rate_hz() >= 1 && in.frame_rate_hz() <= 1000)) {
      return SessionError("frame_rate_hz",
                          absl::StrCat(in.frame_rate_hz(), " is outside 1..1000 (0: 30)"));
    }
    options.frame_time_s = 1.0 / in.frame_rate_hz();
  }
  if (in.penetration_guard_rounds() > static_cast<uint32_t>(kMaxGuardRounds)) {
    return SessionError(
        "penetration_guard_rounds",
        absl::StrCat(in.penetration_guard_rounds(), " is outside 0..", kMaxGuardRounds));
  }
  options.guard_rounds = static_cast<int>(in.penetration_guard_rounds());
  switch (in.interaction_falloff()) {
    case v1::CONTACT_FALLOFF:
      options.interaction_falloff = InteractionFalloff::kContact;
      break;
    case v1::PAPER_FALLOFF:
      options.interaction_falloff = InteractionFalloff::kPaper;
      break;
    default:
      return SessionError("interaction_falloff",
                          absl::StrCat("unknown value ", in.interaction_falloff()));
  }
  // The one check of the options, as the batch program's (the message names the field).
  if (absl::Status s = options.Validate(); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("session.", s.message()));
  }

  switch (in.overload_policy()) {
    case v1::LATEST_ONLY:
      if (in.queue_capacity() != 0) {
        return SessionError("queue_capacity", "applies to the QUEUE policy only");
      }
      *policy = {StreamPolicy::Overload::kLatestOnly, 1};
      return absl::OkStatus();
    case v1::QUEUE: {
      const uint32_t c = in.queue_capacity() == 0 ? kDefaultQueueCapacity : in.queue_capacity();
      if (c > static_cast<uint32_t>(kMaxQueueCapacity)) {
        return SessionError("queue_capacity", absl::StrCat(c, " is beyond the maximum of ",
                                                           kMaxQueueCapacity));
      }
      *policy = {StreamPolicy::Overload::kQueue, static_cast<int>(c)};
      return absl::OkStatus();
    }
    default:
      return SessionError("overload_policy",
                          absl::StrCat("unknown value ", in.overload_policy()));
  }
}

}  // namespace aura::server
