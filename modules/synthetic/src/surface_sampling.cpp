#include <pcl/kinematics/synthetic/surface_sampling.h>

#include <pcl/kinematics/common/exceptions.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {

Vertices
sampleSurfacePoints (const TriangleMesh& mesh, int count, std::uint64_t seed)
{
  if (count < 1)
    throw KinematicsException ("surface sampling: the point count must be at least 1, got " + std::to_string (count));
  const Vertices& vertices = mesh.vertices ();
  const Faces& faces = mesh.faces ();
  std::vector<double> cumulative_area (static_cast<std::size_t> (faces.rows ()));
  std::partial_sum (mesh.faceAreas ().begin (), mesh.faceAreas ().end (), cumulative_area.begin ());
  const double total = cumulative_area.empty () ? 0.0 : cumulative_area.back ();
  if (!(total > 0.0))
    throw KinematicsException ("surface sampling: the mesh has no area (no triangles, or only degenerate ones)");

  std::mt19937_64 random (seed);
  std::uniform_real_distribution<double> unit (0.0, 1.0);
  Vertices points (count, 3);
  for (int i = 0; i < count; ++i)
  {
    const double at = unit (random) * total;
    const auto f = std::min<Eigen::Index> (
        std::upper_bound (cumulative_area.begin (), cumulative_area.end (), at) - cumulative_area.begin (), faces.rows () - 1);
    // Uniform in the triangle: fold the unit square's upper half back onto the lower one.
    double u = unit (random), v = unit (random);
    if (u + v > 1.0)
    {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d a = vertices.row (faces (f, 0)), b = vertices.row (faces (f, 1)), c = vertices.row (faces (f, 2));
    points.row (i) = (a + u * (b - a) + v * (c - a)).transpose ();
  }
  return points;
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
