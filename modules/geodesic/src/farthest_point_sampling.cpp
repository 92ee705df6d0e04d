#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/geodesic/farthest_point_sampling.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace kinematics {
namespace {

/** How many bases each component gets: proportional to its area, at least one, at most its
  * vertex count. */
std::vector<int>
basesPerComponent (const TriangleMesh& mesh, int count)
{
  const MeshTopology& topology = mesh.topology ();
  std::vector<double> component_area (topology.componentCount (), 0.0);
  for (int v = 0; v < mesh.vertexCount (); ++v)
    component_area[topology.componentOf ()[v]] += mesh.vertexAreas ()[v];
  const double total_area = mesh.area ();
  std::vector<int> quota (topology.componentCount ());
  for (int c = 0; c < topology.componentCount (); ++c)
  {
    const double share = total_area > 0.0 ? component_area[c] / total_area : 0.0;
    quota[c] = std::clamp (static_cast<int> (std::lround (share * count)), 1, topology.componentSizes ()[c]);
  }
  return quota;
}

}  // namespace

FarthestPointSamples
sampleFarthestPoints (GeodesicDistance& geodesic, int count)
{
  const TriangleMesh& mesh = geodesic.getInputMesh ();
  if (count < 1)
    throw KinematicsException ("farthest-point sampling needs at least one sample, got " +
                               std::to_string (count));
  const int n = mesh.vertexCount ();
  const MeshTopology& topology = mesh.topology ();
  const std::vector<int> quota = basesPerComponent (mesh, count);

  FarthestPointSamples samples;
  samples.cell_of.assign (n, -1);
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant (n, kUnreachable);
  std::vector<int> taken (topology.componentCount (), 0);
  std::vector<int> first_vertex (topology.componentCount (), -1);
  for (int v = n - 1; v >= 0; --v)
    first_vertex[topology.componentOf ()[v]] = v;

  for (int c = 0; c < topology.componentCount (); ++c)
  {
    int next = first_vertex[c];
    while (taken[c] < quota[c])
    {
      const int k = static_cast<int> (samples.bases.size ());
      samples.bases.push_back (next);
      samples.fields.emplace_back ();
      geodesic.compute (next, samples.fields.back ());
      const Eigen::VectorXd& field = samples.fields.back ();
      ++taken[c];
      // Update the distance to the nearest base and pick the farthest vertex as the next base.
      double farthest = -1.0;
      for (int v = 0; v < n; ++v)
      {
        if (topology.componentOf ()[v] != c)
          continue;
        if (field[v] < nearest[v])
        {
          nearest[v] = field[v];
          samples.cell_of[v] = k;
        }
        if (nearest[v] > farthest)
        {
          farthest = nearest[v];
          next = v;
        }
      }
      if (farthest <= 0.0)
        break;  // every vertex of the component is a base already
    }
  }
  return samples;
}

}  // namespace kinematics
}  // namespace pcl
