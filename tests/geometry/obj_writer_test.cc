#include "core/geometry/obj_writer.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/geometry/test_meshes.h"

namespace aura {
namespace {

// Two triangles over the unit square, with coordinates that show the number format: 9
// significant digits, no trailing zeros, signs kept.
TEST(ObjWriter, TwoTrianglesKnownText) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0,       //
      1, 0, -2.5,       //
      1, 1.0 / 3, 0.1,  //
      0, 1, 1e-10;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  std::ostringstream out;
  out.precision(3);
  WriteObj(m, out, "square, metres");
  EXPECT_EQ(out.str(),
            "# square, metres\n"
            "v 0 0 0\n"
            "v 1 0 -2.5\n"
            "v 1 0.333333333 0.1\n"
            "v 0 1 1e-10\n"
            "f 1 2 3\n"
            "f 1 3 4\n");
  EXPECT_EQ(out.precision(), 3);  // restored for the caller's own output
}

// Faces are 1-based: the corner tetrahedron's vertex 0 is "1", its last vertex "4"; no
// comment line without a comment.
TEST(ObjWriter, TetrahedronFacesAreOneBased) {
  std::ostringstream out;
  WriteObj(testing_meshes::CornerTetrahedron(), out);
  EXPECT_EQ(out.str(),
            "v 0 0 0\n"
            "v 1 0 0\n"
            "v 0 1 0\n"
            "v 0 0 1\n"
            "f 1 3 2\n"
            "f 1 2 4\n"
            "f 1 4 3\n"
            "f 2 3 4\n");
}

}  // namespace
}  // namespace aura
