#include "core/geometry/obj_writer.h"

#include <ostream>

namespace aura {

void WriteObj(const TriMesh& mesh, std::ostream& out, std::string_view comment) {
  const std::streamsize precision = out.precision(9);
  if (!comment.empty()) out << "# " << comment << '\n';
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    out << "v " << mesh.V(v, 0) << ' ' << mesh.V(v, 1) << ' ' << mesh.V(v, 2) << '\n';
  }
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    out << "f " << mesh.F(f, 0) + 1 << ' ' << mesh.F(f, 1) + 1 << ' ' << mesh.F(f, 2) + 1 << '\n';
  }
  out.precision(precision);
}

}  // namespace aura
