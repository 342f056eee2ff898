// Dense array types shared by every area of the engine. Row-major so that one vertex's
// x, y, z are contiguous: the layout the asset file, TetGen's files and the skinning loops use.
#pragma once

#include <Eigen/Core>

namespace aura {

// #V x 3 positions in metres; the frame is named by the owner (rest/character or world).
using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
// #F x 3 vertex indices, counter-clockwise seen from outside.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
// #T x 4 vertex indices, positively oriented: dot(b - a, cross(c - a, d - a)) > 0.
using Tetrahedra = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

// A closed triangle surface (skin, offset surface).
struct TriMesh {
  Vertices V;
  Triangles F;
};

}  // namespace aura
