// author_test_scenes DIR KIND...: authors each test scene kind (tests/scene/test_scenes.h) into
// DIR; the ctest fixtures that the scene-reading tests require.
#include <cstdio>
#include <string>

#include "tests/scene/test_scenes.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: author_test_scenes DIR KIND...\n");
    return 2;
  }
  int failed = 0;
  for (int i = 2; i < argc; ++i) {
    const auto kind = aura::scene::SceneKindByName(argv[i]);
    if (!kind) {
      std::fprintf(stderr, "unknown scene kind %s\n", argv[i]);
      return 2;
    }
    const absl::Status s = aura::testing_scene::AuthorAndWriteTestScene(*kind, argv[1]);
    std::printf("%s: %s\n", argv[i], s.ok() ? "written" : std::string(s.message()).c_str());
    failed += !s.ok();
  }
  return failed == 0 ? 0 : 1;
}
