// Runs the TetGen PROGRAM (Debian's /usr/bin/tetgen, 1.5) on a piecewise linear complex of
// triangles and reads back the tetrahedral mesh. We run the program rather than link the
// library so that TetGen's AGPL code stays out of our binaries.
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/common/types.h"

namespace aura {

// A PLC: points (metres, any frame), triangular facets with a marker each, and hole points
// (one inside each region that must stay empty).
struct TetgenInput {
  Vertices points;
  Triangles facets;
  std::vector<int> facet_markers;  // one per facet, > 0
  Vertices holes;                  // #H x 3
  // Extra points strictly inside the region to insert as vertices (written as isolated PLC
  // nodes, not with -i); they come right after `points` in the output.
  Vertices interior_points;
};

struct TetgenOutput {
  // The first points.rows() rows are the input points (values copied from the input, so they
  // are bit-identical); then the interior points and TetGen's Steiner points.
  Vertices V;
  Tetrahedra T;  // as TetGen wrote them (orientation not yet normalised)
  // Boundary faces from the .face file with their markers (TetGen's own orientation).
  Triangles boundary_faces;
  std::vector<int> boundary_markers;
  double seconds = 0;  // wall time of the program
};

// Absolute path of `program` if it is a path to an executable file, else its first match on
// PATH; "" if not found. Empty `program` means "tetgen".
std::string FindTetgen(const std::string& program = "");

// TetGen switches for a boundary-preserving quality mesh: -p (PLC) -Y (no Steiner point on
// the input facets) -q<ratio>/<dihedral> (quality) -Q (quiet).
std::string TetgenSwitches(double radius_edge_ratio, double min_dihedral_deg);

// Writes `in` as a .smesh in a fresh temporary directory, runs TetGen with `switches`, parses
// .node/.ele/.face and removes the directory. Fails with the reason (and TetGen's log tail):
// NOT_FOUND when the program is missing, INVALID_ARGUMENT for a facet without its marker,
// INTERNAL when it cannot run, fails, produces no mesh, or moved/dropped an input point.
absl::StatusOr<TetgenOutput> RunTetgen(const TetgenInput& in, const std::string& switches,
                                       const std::string& program = "");

}  // namespace aura
