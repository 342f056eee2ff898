// One BodyModel (and the built-in cast made from it) per test binary: building the template
// takes seconds, so every body test shares this one.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "core/body/body_model.h"
#include "core/geometry/obj_writer.h"

namespace aura::testing_body {

inline const BodyModel& SharedModel() {
  static const BodyModel model = BodyModel::Build([](std::string_view s) {
    std::printf("[body model] %.*s\n", static_cast<int>(s.size()), s.data());
  });
  return model;
}

// The built-in cast, in BuiltInCast() order. With AURA_BODY_OBJ_DIR set, each is also
// written there as <name>.obj for inspection.
inline const std::vector<Body>& SharedCast() {
  static const std::vector<Body> cast = [] {
    std::vector<Body> out;
    const char* dir = std::getenv("AURA_BODY_OBJ_DIR");
    for (const BodyShape& shape : BuiltInCast()) {
      out.push_back(SharedModel().MakeBody(shape));
      if (dir) {
        std::ofstream obj(std::string(dir) + "/" + shape.name + ".obj");
        WriteObj(out.back().skin, obj, shape.name);
      }
    }
    return out;
  }();
  return cast;
}

}  // namespace aura::testing_body
