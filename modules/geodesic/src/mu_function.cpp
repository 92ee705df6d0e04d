#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/parallel.h>
#include <pcl/kinematics/geodesic/farthest_point_sampling.h>
#include <pcl/kinematics/geodesic/mu_function.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace kinematics {
namespace {

}  // namespace

Eigen::VectorXd
MuFunction::vertexWeights () const
{
  if (weighting_ == MuWeighting::Vertex)
    return Eigen::VectorXd::Ones (mesh_.vertexCount ());
  return mesh_.vertexAreas ();
}

void
MuFunction::compute (Eigen::VectorXd& mu)
{
  if (mesh_.empty ())
    throw KinematicsException ("mu of an empty mesh");
  bases_.clear ();
  if (method_ == MuMethod::Exact)
    computeExact (mu);
  else
    computeSampled (mu);
}

void
MuFunction::computeExact (Eigen::VectorXd& mu) const
{
  // Eq. (1): mu(v) = sum_u w(u) g(v, u), one single-source solve per vertex. Each solve gives
  // its own source's value, so threads share nothing but the output array.
  const int n = mesh_.vertexCount ();
  const Eigen::VectorXd weights = vertexWeights ();
  const std::vector<int>& component_of = mesh_.topology ().componentOf ();
  mu.resize (n);
  // Sources are dealt out round-robin, one slice per thread, each slice with its own solver.
  const int blocks = std::min (resolveThreadCount (threads_), n);
  parallelFor (blocks, blocks, [&] (int block) {
    GeodesicDistance geodesic (mesh_, geodesic_method_);
    Eigen::VectorXd distances;
    for (int v = block; v < n; v += blocks)
    {
      geodesic.compute (v, distances);
      double sum = 0.0;
      for (int u = 0; u < n; ++u)
        if (component_of[u] == component_of[v])
          sum += weights[u] * distances[u];
      mu[v] = sum;
    }
  });
}

void
MuFunction::computeSampled (Eigen::VectorXd& mu)
{
  if (sample_count_ < 1)
    throw KinematicsException ("the sampled mu needs at least one base vertex, got " +
                               std::to_string (sample_count_));
  // Hilaga et al. 2001: mu(v) ~ sum_k W_k g(v, b_k), W_k the weight of the Voronoi cell of base
  // b_k. The fields come from the farthest-point sampling itself (no extra solve).
  GeodesicDistance geodesic (mesh_, geodesic_method_);
  const FarthestPointSamples samples = sampleFarthestPoints (geodesic, sample_count_);
  const Eigen::VectorXd weights = vertexWeights ();
  const int n = mesh_.vertexCount ();
  Eigen::VectorXd cell_weight = Eigen::VectorXd::Zero (static_cast<Eigen::Index> (samples.bases.size ()));
  for (int v = 0; v < n; ++v)
    cell_weight[samples.cell_of[v]] += weights[v];

  const std::vector<int>& component_of = mesh_.topology ().componentOf ();
  mu.setZero (n);
  for (std::size_t k = 0; k < samples.bases.size (); ++k)
  {
    const int component = component_of[samples.bases[k]];
    const Eigen::VectorXd& field = samples.fields[k];
    for (int v = 0; v < n; ++v)
      if (component_of[v] == component)
        mu[v] += cell_weight[k] * field[v];
  }
  bases_ = samples.bases;
}

Eigen::VectorXd
normalizeMu (const TriangleMesh& mesh, const Eigen::VectorXd& mu)
{
  const MeshTopology& topology = mesh.topology ();
  if (mu.size () != mesh.vertexCount ())
    throw KinematicsException ("mu has " + std::to_string (mu.size ()) + " values for " +
                               std::to_string (mesh.vertexCount ()) + " vertices");
  std::vector<double> lo (topology.componentCount (), kUnreachable);
  std::vector<double> hi (topology.componentCount (), 0.0);
  for (int v = 0; v < mesh.vertexCount (); ++v)
  {
    const int c = topology.componentOf ()[v];
    lo[c] = std::min (lo[c], mu[v]);
    hi[c] = std::max (hi[c], mu[v]);
  }
  Eigen::VectorXd normalized (mu.size ());
  for (int v = 0; v < mesh.vertexCount (); ++v)
  {
    const int c = topology.componentOf ()[v];
    normalized[v] = hi[c] > 0.0 ? (mu[v] - lo[c]) / hi[c] : 0.0;
  }
  return normalized;
}

Eigen::VectorXd
muHistogram (const Eigen::VectorXd& normalized_mu, const Eigen::VectorXd& weights, int bins)
{
  if (bins < 1)
    throw KinematicsException ("a mu histogram needs at least one bin, got " + std::to_string (bins));
  if (weights.size () != 0 && weights.size () != normalized_mu.size ())
    throw KinematicsException ("mu histogram: " + std::to_string (weights.size ()) + " weights for " +
                               std::to_string (normalized_mu.size ()) + " values");
  // Linear binning: a value splits its weight between the two nearest bin centres, so that a
  // value moving a little moves the histogram a little (hard bins jump), which keeps the
  // frame-to-frame correlation of Eq. (2) from flickering on noise.
  if (!normalized_mu.allFinite ())
    throw KinematicsException ("mu histogram of values that are not all finite");
  Eigen::VectorXd histogram = Eigen::VectorXd::Zero (bins);
  for (Eigen::Index v = 0; v < normalized_mu.size (); ++v)
  {
    const double weight = weights.size () ? weights[v] : 1.0;
    const double position = std::clamp (normalized_mu[v], 0.0, 1.0) * bins - 0.5;
    const int lower = static_cast<int> (std::floor (position));
    const double upper_share = position - lower;
    histogram[std::clamp (lower, 0, bins - 1)] += weight * (1.0 - upper_share);
    histogram[std::clamp (lower + 1, 0, bins - 1)] += weight * upper_share;
  }
  const double total = histogram.sum ();
  if (total > 0.0)
    histogram /= total;
  return histogram;
}

}  // namespace kinematics
}  // namespace pcl
