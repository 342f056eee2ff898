// Isotropic surface remeshing after Botsch & Kobbelt, "A remeshing approach to multiresolution
// modeling" (SGP 2004): split long edges, collapse short ones, flip edges toward valence 6,
// relax tangentially, project back onto the surface. Used for the body template skin (onto
// its implicit surface) and for the aura mesh's outer offset surface (onto a distance-grid
// iso-surface); it knows nothing about either.
#pragma once

#include <functional>

#include <Eigen/Core>

#include "core/common/types.h"

namespace aura {

struct RemeshOptions {
  // Desired edge length (metres, > 0) at a point of the surface, in the input mesh's frame.
  // Edges longer than 4/3 of it are split, shorter than 4/5 of it collapsed. Evaluated once
  // per vertex per iteration (and for new vertices), so it may cost a few microseconds.
  std::function<double(const Eigen::Vector3d&)> target_edge_length;
  // Closest point on the true surface to a point near it (metres, same frame). Empty: the
  // vertices are only relaxed tangentially (the surface slowly drifts; fine for tests only).
  // Must be safe to call concurrently from several threads.
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> project;
  // Outer iterations of split / collapse / flip / relax / project.
  int iterations = 10;
  // Tangential relaxation step toward the one-ring centroid, in (0, 1].
  double relaxation = 0.5;
};

// Remeshes a closed, consistently oriented 2-manifold triangle mesh (as AnalyzeTopology
// reports it). The output is again a closed, oriented 2-manifold of the same genus and
// orientation with no unused vertices: every collapse checks the link condition, keeps
// valences >= 3 and rejects any face normal turning by more than ~70 degrees; every flip
// checks that the new edge does not exist yet and that the new faces do not fold. Expected
// vertex count of a sphere-like surface: about area / (sqrt(3)/2 * L^2) for edge length L.
// Deterministic for a given input (the parallel steps are per-vertex maps).
TriMesh Remesh(const TriMesh& input, const RemeshOptions& options);

// Smallest interior angle over all faces, radians (quality measure for tests and logs).
double MinimumAngle(const TriMesh& mesh);

}  // namespace aura
