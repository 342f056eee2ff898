// The authored scenes the tests share: every kind on the test cast's average man (A) and woman
// (B), 1.5 s at 30 fps. Authoring one takes tens of seconds, and ctest runs each test case in
// its own process, so the `author_test_scene_*` fixtures author each kind once per suite run
// into the build tree (a JSON file per kind, every double written exactly) and ctest tells the
// tests that need them where (environment AURA_TEST_SCENE_DIR). A binary run by hand, without
// it, authors them itself, so it never reads scenes older than its build.
#pragma once

#include <array>
#include <string>

#include "absl/status/status.h"
#include "core/retarget/runtime_character.h"
#include "core/scene/scene_author.h"

namespace aura::testing_scene {

inline constexpr double kFps = 30;
inline constexpr double kSeconds = 1.5;

// The actors, from the test cast (AURA_SCENE_CAST_DIR overrides it: then nothing is read from
// the scene cache, which was authored on the test cast). Null models if it cannot be read.
const std::array<RuntimeCharacter, 2>& Actors();

// The scene of `kind`: loaded from $AURA_TEST_SCENE_DIR when set, else authored (once per
// process). An empty scene (no frames) after a failure, which is reported.
const scene::AuthoredScene& TestScene(scene::SceneKind kind);

// Authors `kind` on Actors() and writes it into `dir`, where TestScene looks (atomically: a
// temporary file, then a rename).
absl::Status AuthorAndWriteTestScene(scene::SceneKind kind, const std::string& dir);

}  // namespace aura::testing_scene
