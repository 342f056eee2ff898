// The scene script without characters: kinds by name, envelope shape and contact phases.
#include "core/scene/scene_script.h"

#include <gtest/gtest.h>

namespace aura::scene {
namespace {

TEST(SceneKindTest, EveryKindRoundTripsByName) {
  ASSERT_EQ(SceneKinds().size(), 4u);
  for (const SceneKindInfo& info : SceneKinds()) {
    EXPECT_EQ(SceneKindByName(info.name), info.kind);
    EXPECT_EQ(SceneKindName(info.kind), info.name);
    EXPECT_FALSE(info.description.empty());
  }
  EXPECT_FALSE(SceneKindByName("waltz").has_value());
}

TEST(SceneScriptTest, EnvelopeRisesHoldsAndFallsSmoothly) {
  for (const SceneKindInfo& info : SceneKinds()) {
    const SceneScript script = MakeScript(info.kind, 2.0);
    ASSERT_FALSE(script.windows.empty()) << info.name;
    ASSERT_FALSE(script.goals.empty()) << info.name;
    EXPECT_EQ(SampleScript(script, 0).envelope, 0) << info.name;
    EXPECT_NEAR(SampleScript(script, 2.0).envelope, 0, 1e-9) << info.name;
    int contact = 0;
    double previous = 0, max_step = 0;
    for (int f = 0; f <= 60; ++f) {
      const ScriptSample s = SampleScript(script, f / 30.0);
      EXPECT_GE(s.envelope, 0);
      EXPECT_LE(s.envelope, 1);
      EXPECT_LE(std::abs(s.slide), 1 + 1e-12);
      if (s.contact_phase) {
        ++contact;
        EXPECT_EQ(s.envelope, 1) << info.name << " frame " << f;
      }
      max_step = std::max(max_step, std::abs(s.envelope - previous));
      previous = s.envelope;
    }
    EXPECT_GE(contact, 6) << info.name;
    EXPECT_LT(max_step, 0.3) << info.name;  // no jumps at 30 fps
  }
}

TEST(SceneScriptTest, PunchHasTwoWindowsWithOneGoalEach) {
  const SceneScript script = MakeScript(SceneKind::kPunch, 2.0);
  ASSERT_EQ(script.windows.size(), 2u);
  EXPECT_EQ(
      SampleScript(script, 0.5 * (script.windows[0].full + script.windows[0].hold_end)).window, 0);
  EXPECT_EQ(
      SampleScript(script, 0.5 * (script.windows[1].full + script.windows[1].hold_end)).window, 1);
}

}  // namespace
}  // namespace aura::scene
