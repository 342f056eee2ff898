// Importing a family of characters: several glTF files of one topology and rig that differ
// only in shape (MakeHuman bodies, a parametric model's exports). Vertex i must be the same
// body point in every member, which later stages (shape interpolation, shared aura meshes)
// rely on, so a member with a different skin topology is refused rather than remeshed.
#pragma once

#include <string>
#include <vector>

#include "core/io/gltf_import.h"

namespace aura {

struct FamilyImport {
  std::vector<Body> bodies;           // in `paths` order; bodies[0] is the template
  std::vector<ImportReport> reports;  // one per body
};

// Imports every file with `options`. The skin topology compared is the welded, hole-closed one
// (gltf_import.h): each member must have the template's vertex count and the identical
// triangle list (same rows, same order). Fails on the first file that does not import or does
// not match, with kTopologyMismatch naming the file and what differs (vertex count, triangle
// count, or the first differing triangle). An empty `paths` is an error.
absl::StatusOr<FamilyImport> ImportGltfFamily(const std::vector<std::string>& paths,
                                              const ImportOptions& options = {});

// "" if `member` has `reference`'s topology, else what differs (for the error message).
std::string CompareTopology(const TriMesh& reference, const TriMesh& member);

}  // namespace aura
