#include "core/body/debug_obj.h"

#include <cstdio>

namespace aura {

bool WriteObj(const TriMesh& mesh, const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (!file) return false;
  for (int v = 0; v < mesh.V.rows(); ++v)
    std::fprintf(file, "v %.6f %.6f %.6f\n", mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
  for (int f = 0; f < mesh.F.rows(); ++f)
    std::fprintf(file, "f %d %d %d\n", mesh.F(f, 0) + 1, mesh.F(f, 1) + 1, mesh.F(f, 2) + 1);
  return std::fclose(file) == 0;
}

}  // namespace aura
