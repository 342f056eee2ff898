#include "core/io/family.h"

#include <sstream>

namespace aura {

std::string CompareTopology(const TriMesh& reference, const TriMesh& member) {
  std::ostringstream s;
  if (member.V.rows() != reference.V.rows()) {
    s << member.V.rows() << " skin vertices after welding, the template has " << reference.V.rows();
  } else if (member.F.rows() != reference.F.rows()) {
    s << member.F.rows() << " triangles, the template has " << reference.F.rows();
  } else {
    int differing = 0, first = -1;
    for (Eigen::Index f = 0; f < member.F.rows(); ++f) {
      if (member.F.row(f) != reference.F.row(f)) {
        if (first < 0) first = static_cast<int>(f);
        ++differing;
      }
    }
    if (differing > 0) {
      s << differing << " triangles differ from the template's, first triangle " << first << " = ("
        << member.F.row(first) << ") vs (" << reference.F.row(first) << ")";
    }
  }
  return s.str();
}

absl::StatusOr<FamilyImport> ImportGltfFamily(const std::vector<std::string>& paths,
                                              const ImportOptions& options) {
  if (paths.empty()) {
    return ImportError(ImportFailure::kInvalidFile, "", "a family needs at least one file");
  }
  FamilyImport family;
  for (const std::string& path : paths) {
    ImportResult r = ImportGltfCharacter(path, options);
    if (!r.ok()) return r.status();
    if (!family.bodies.empty()) {
      const std::string diff = CompareTopology(family.bodies[0].skin, r->body.skin);
      if (!diff.empty()) {
        return ImportError(ImportFailure::kTopologyMismatch, path,
                           "skin topology differs from the family template " + paths[0] + ": " +
                               diff + "; all members must be exported from one base mesh");
      }
    }
    family.bodies.push_back(std::move(r->body));
    family.reports.push_back(std::move(r->report));
  }
  return family;
}

}  // namespace aura
