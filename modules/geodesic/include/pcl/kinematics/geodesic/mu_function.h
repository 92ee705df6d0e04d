#pragma once

#include <pcl/kinematics/geodesic/geodesic_distance.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief How mu is evaluated. */
enum class MuMethod
{
  /** Every vertex is a source: the sum of Eq. (1) exactly, for the chosen geodesic method.
    * Quadratic in the vertex count; spread over the threads. */
  Exact,
  /** Hilaga et al. (2001): distances from K farthest-point base vertices, each weighted by
    * the area (or vertex count) of its geodesic Voronoi cell. K solves instead of N. */
  Sampled
};

/** \brief What each vertex u contributes to the sum of Eq. (1). */
enum class MuWeighting
{
  /** mu(v) = sum_u A(u) g(v, u), with A the barycentric vertex area: independent of how
    * finely each frame is triangulated, which is what 3D video with per-frame connectivity
    * needs. */
  Area,
  /** mu(v) = sum_u g(v, u), Eq. (1) to the letter. */
  Vertex
};

/** \brief The mu function of Eq. (1): the sum of geodesic distances from a vertex to all the
  * others, computed per connected component (a vertex sums over its own component only, so a
  * frame in several pieces gives finite values everywhere).
  *
  * \code
  * pcl::kinematics::MuFunction mu_function;
  * mu_function.setInputMesh (mesh);
  * Eigen::VectorXd mu;
  * mu_function.compute (mu);
  * \endcode
  */
class MuFunction
{
public:
  using Ptr = std::shared_ptr<MuFunction>;
  using ConstPtr = std::shared_ptr<const MuFunction>;

  /** \brief Sets the mesh. */
  void
  setInputMesh (const TriangleMesh& mesh) { mesh_ = mesh; }

  /** \brief The mesh. */
  const TriangleMesh&
  getInputMesh () const { return mesh_; }

  /** \brief Exact or sampled evaluation (default Sampled). */
  void
  setMethod (MuMethod method) { method_ = method; }

  /** \brief The evaluation method. */
  MuMethod
  getMethod () const { return method_; }

  /** \brief Number of base vertices of the sampled method (default 64). The sampling keeps one
    * distance field per base: K x N doubles of memory.
    */
  void
  setSampleCount (int count) { sample_count_ = count; }

  /** \brief Number of base vertices of the sampled method. */
  int
  getSampleCount () const { return sample_count_; }

  /** \brief Geodesic approximation (default Dijkstra: see doc/geodesic.md for the measurements
    * behind the choice). */
  void
  setGeodesicMethod (GeodesicMethod method) { geodesic_method_ = method; }

  /** \brief Geodesic approximation in use. */
  GeodesicMethod
  getGeodesicMethod () const { return geodesic_method_; }

  /** \brief Area or vertex weighting of Eq. (1) (default Area). */
  void
  setWeighting (MuWeighting weighting) { weighting_ = weighting; }

  /** \brief The weighting in use. */
  MuWeighting
  getWeighting () const { return weighting_; }

  /** \brief Threads for the exact method (default 0: all hardware threads). */
  void
  setThreads (int threads) { threads_ = threads; }

  /** \brief Threads for the exact method. */
  int
  getThreads () const { return threads_; }

  /** \brief Evaluates mu at every vertex.
    * \throws KinematicsException when the mesh is empty or the settings are invalid.
    */
  void
  compute (Eigen::VectorXd& mu);

  /** \brief The base vertices of the last sampled computation (empty after an exact one). */
  const std::vector<int>&
  getBaseVertices () const { return bases_; }

private:
  Eigen::VectorXd
  vertexWeights () const;
  void
  computeExact (Eigen::VectorXd& mu) const;
  void
  computeSampled (Eigen::VectorXd& mu);

  TriangleMesh mesh_;
  MuMethod method_ = MuMethod::Sampled;
  int sample_count_ = 64;
  GeodesicMethod geodesic_method_ = GeodesicMethod::Dijkstra;
  MuWeighting weighting_ = MuWeighting::Area;
  int threads_ = 0;
  std::vector<int> bases_;
};

/** \brief Hilaga's normalisation, per connected component: (mu - min mu) / max mu, in [0, 1). */
Eigen::VectorXd
normalizeMu (const TriangleMesh& mesh, const Eigen::VectorXd& mu);

/** \brief Histogram of normalised mu over [0, 1] in \a bins equal bins, each vertex counted
  * with its weight (\a weights empty: 1 each) and shared linearly between the two nearest bin
  * centres, normalised to sum 1.
  * \throws KinematicsException when \a bins < 1 or the sizes disagree.
  */
Eigen::VectorXd
muHistogram (const Eigen::VectorXd& normalized_mu, const Eigen::VectorXd& weights, int bins);

}  // namespace kinematics
}  // namespace pcl
