#include <pcl/kinematics/alignment/arap_deformation.h>
#include <pcl/kinematics/common/rotation_fit.h>
#include <pcl/kinematics/common/exceptions.h>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>
#include <utility>

namespace pcl {
namespace kinematics {
namespace {

/** Cotangents are bounded to +-kMaxCotangent (angles under 0.06 degrees) so that slivers
  * cannot make the system arbitrarily ill-conditioned.
  */
constexpr double kMaxCotangent = 1e3;
/** A face whose doubled area is below this fraction of the product of two of its edge
  * lengths (sine of its angle) has no meaningful cotangents and adds nothing.
  */
constexpr double kDegenerateSine = 1e-12;
/** Non-positive cotangent sums are raised to this fraction of the mean positive weight. */
constexpr double kWeightFloorRatio = 1e-4;

/** Index in topology.edges() of the edge between a and b, or -1. */
int
edgeIndex (const MeshTopology& topology, int a, int b)
{
  const auto& offsets = topology.neighborOffsets ();
  const auto& neighbors = topology.neighbors ();
  for (int k = offsets[a]; k < offsets[a + 1]; ++k)
    if (neighbors[k] == b)
      return topology.neighborEdges ()[k];
  return -1;
}

/** Clamped cotangent weights w_ij = (cot alpha + cot beta) / 2 per edge (see the class
  * documentation for the clamping rules).
  */
Eigen::VectorXd
cotangentWeights (const TriangleMesh& mesh)
{
  const MeshTopology& topology = mesh.topology ();
  Eigen::VectorXd weights = Eigen::VectorXd::Zero (topology.edges ().rows ());
  const Vertices& p = mesh.vertices ();
  for (const int f : topology.validFaces ())
  {
    const Eigen::Vector3i face = mesh.faces ().row (f).transpose ();
    double cotangents[3];
    bool degenerate = false;
    for (int corner = 0; corner < 3; ++corner)
    {
      const Eigen::Vector3d origin = p.row (face[corner]).transpose ();
      const Eigen::Vector3d u = p.row (face[(corner + 1) % 3]).transpose () - origin;
      const Eigen::Vector3d v = p.row (face[(corner + 2) % 3]).transpose () - origin;
      const double sine = u.cross (v).norm ();
      if (!(sine > kDegenerateSine * u.norm () * v.norm ()))
      {
        degenerate = true;
        break;
      }
      cotangents[corner] = std::clamp (u.dot (v) / sine, -kMaxCotangent, kMaxCotangent);
    }
    if (degenerate)
      continue;
    for (int corner = 0; corner < 3; ++corner)
    {
      // The angle at a corner is opposite the edge between the other two vertices.
      const int e = edgeIndex (topology, face[(corner + 1) % 3], face[(corner + 2) % 3]);
      weights[e] += 0.5 * cotangents[corner];
    }
  }
  double positive_sum = 0.0;
  int positive_count = 0;
  for (Eigen::Index e = 0; e < weights.size (); ++e)
    if (weights[e] > 0.0)
    {
      positive_sum += weights[e];
      ++positive_count;
    }
  const double floor
      = kWeightFloorRatio * (positive_count > 0 ? positive_sum / positive_count : 1.0);
  return weights.cwiseMax (floor);
}

std::string
vertexText (int v)
{
  return "vertex " + std::to_string (v);
}

}  // namespace

/** What depends on the reference mesh and the edge weighting only. */
struct ArapDeformation::Geometry
{
  /** CSR adjacency of the reference (half-edges i -> j). */
  std::vector<int> offsets;
  std::vector<int> neighbors;
  /** w_ij per half-edge. */
  std::vector<double> half_edge_weights;
  /** p_i - p_j of the reference per half-edge. */
  Vertices half_edges;
  /** sum_j w_ij (p_i - p_j) per vertex: R_i times it is vertex i's own share of b_i. */
  Vertices weighted_edge_sums;
  /** Left singular vectors of each rest covariance sum_j w_ij e_ij e_ij^T: the local step
    * of a nearly rigid neighbourhood has about these U, so they start its Jacobi sweeps.
    */
  std::vector<Eigen::Matrix3d> rest_left_vectors;
  /** Weight of each topology edge. */
  Eigen::VectorXd edge_weights;
};

/** What depends on the constraint set and lambda as well: the factored system matrix. */
struct ArapDeformation::Factor
{
  /** Vertices without edges and without a constraint: held at their initial position. */
  std::vector<int> free_vertices;
  /** LDL^T of P (L + lambda C (+ identity rows of the free vertices)) P^T. */
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
};

namespace {

/** Solves A x = b for the x, y and z columns at once with the factor P A P^T = L D L^T:
  * each triangular solve walks L once for all three columns (Eigen's solve walks it once
  * per column), which halves the global step's time on 10,000-vertex meshes.
  * \a work must have as many rows as \a b.
  */
template <typename Ldlt>
void
solveThreeColumns (const Ldlt& ldlt, const Vertices& b, Vertices& x, Vertices& work)
{
  const auto& l = ldlt.matrixL ().nestedExpression ();  // strictly lower, unit diagonal implied
  const auto& d = ldlt.vectorD ();
  const auto& perm = ldlt.permutationP ().indices ();
  const Eigen::Index n = b.rows ();
  const int* outer = l.outerIndexPtr ();
  const int* inner = l.innerIndexPtr ();
  const double* value = l.valuePtr ();
  double* y = work.data ();
  for (Eigen::Index i = 0; i < n; ++i)
    work.row (perm[i]) = b.row (i);
  for (Eigen::Index j = 0; j < n; ++j)  // L y' = y, column by column
  {
    const double y0 = y[3 * j], y1 = y[3 * j + 1], y2 = y[3 * j + 2];
    for (int k = outer[j]; k < outer[j + 1]; ++k)
    {
      double* yi = y + 3 * inner[k];
      yi[0] -= value[k] * y0;
      yi[1] -= value[k] * y1;
      yi[2] -= value[k] * y2;
    }
  }
  for (Eigen::Index j = 0; j < n; ++j)
    work.row (j) /= d[j];
  for (Eigen::Index j = n - 1; j >= 0; --j)  // L^T y'' = y', row by row of L^T
  {
    double s0 = y[3 * j], s1 = y[3 * j + 1], s2 = y[3 * j + 2];
    for (int k = outer[j]; k < outer[j + 1]; ++k)
    {
      const double* yi = y + 3 * inner[k];
      s0 -= value[k] * yi[0];
      s1 -= value[k] * yi[1];
      s2 -= value[k] * yi[2];
    }
    y[3 * j] = s0;
    y[3 * j + 1] = s1;
    y[3 * j + 2] = s2;
  }
  x.resize (n, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    x.row (i) = work.row (perm[i]);
}

}  // namespace

ArapDeformation::ArapDeformation () = default;
ArapDeformation::~ArapDeformation () = default;
ArapDeformation::ArapDeformation (const ArapDeformation& other) = default;
ArapDeformation&
ArapDeformation::operator= (const ArapDeformation& other) = default;
ArapDeformation::ArapDeformation (ArapDeformation&& other) noexcept = default;
ArapDeformation&
ArapDeformation::operator= (ArapDeformation&& other) noexcept = default;

void
ArapDeformation::setInputMesh (const TriangleMesh::ConstPtr& reference)
{
  if (!reference)
    throw KinematicsException ("ArapDeformation: the reference mesh is null");
  if (reference->empty ())
    throw KinematicsException ("ArapDeformation: the reference mesh has no vertices");
  reference_ = reference;
  geometry_.reset ();
  factor_.reset ();
  rotations_.clear ();  // a warm start belongs to the old mesh
}

void
ArapDeformation::setConstraintVertices (std::vector<int> indices, std::vector<double> weights)
{
  if (weights.empty ())
    weights.assign (indices.size (), 1.0);
  if (weights.size () != indices.size ())
    throw KinematicsException ("ArapDeformation: " + std::to_string (indices.size ()) +
                               " constraint vertices but " + std::to_string (weights.size ()) +
                               " weights");
  std::unordered_set<int> seen;
  seen.reserve (indices.size ());
  for (std::size_t k = 0; k < indices.size (); ++k)
  {
    if (indices[k] < 0)
      throw KinematicsException ("ArapDeformation: constraint " + std::to_string (k) +
                                 " has the negative vertex index " + std::to_string (indices[k]));
    if (!seen.insert (indices[k]).second)
      throw KinematicsException ("ArapDeformation: " + vertexText (indices[k]) +
                                 " is constrained twice");
    if (!(weights[k] > 0.0) || !std::isfinite (weights[k]))
      throw KinematicsException ("ArapDeformation: constraint weight of " +
                                 vertexText (indices[k]) + " is " + std::to_string (weights[k]) +
                                 ", not positive and finite");
  }
  constraint_indices_ = std::move (indices);
  constraint_weights_ = std::move (weights);
  factor_.reset ();
}

void
ArapDeformation::setConstraintWeight (double weight)
{
  if (!(weight > 0.0) || !std::isfinite (weight))
    throw KinematicsException (
        "ArapDeformation: the constraint weight must be positive and finite, not "
        + std::to_string (weight));
  if (weight != constraint_weight_)
  {
    constraint_weight_ = weight;
    factor_.reset ();
  }
}

void
ArapDeformation::setIterations (int iterations)
{
  if (iterations < 1)
    throw KinematicsException ("ArapDeformation: at least one iteration is needed, not " +
                               std::to_string (iterations));
  iterations_ = iterations;
}

void
ArapDeformation::setEdgeWeighting (EdgeWeighting weighting)
{
  if (weighting != weighting_)
  {
    weighting_ = weighting;
    geometry_.reset ();
    factor_.reset ();
  }
}

void
ArapDeformation::setEdgeWeightScales (Eigen::VectorXd scales)
{
  for (Eigen::Index e = 0; e < scales.size (); ++e)
    if (!(scales[e] > 0.0) || !std::isfinite (scales[e]))
      throw KinematicsException ("ArapDeformation: the weight factor of edge " +
                                 std::to_string (e) + " is " + std::to_string (scales[e]) +
                                 ", not positive and finite");
  edge_scales_ = std::move (scales);
  geometry_.reset ();
  factor_.reset ();
}

bool
ArapDeformation::isFactorized () const
{
  return static_cast<bool> (factor_);
}

const ArapDeformation::Geometry&
ArapDeformation::prepareGeometry ()
{
  if (geometry_)
    return *geometry_;
  if (!reference_)
    throw KinematicsException ("ArapDeformation: no reference mesh (call setInputMesh first)");
  const TriangleMesh& mesh = *reference_;
  const MeshTopology& topology = mesh.topology ();
  const int n = mesh.vertexCount ();
  auto geometry = std::make_shared<Geometry> ();
  geometry->edge_weights = weighting_ == EdgeWeighting::Cotangent
                               ? cotangentWeights (mesh)
                               : Eigen::VectorXd::Ones (topology.edges ().rows ());
  if (edge_scales_.size () > 0)
  {
    if (edge_scales_.size () != topology.edges ().rows ())
      throw KinematicsException ("ArapDeformation: " + std::to_string (edge_scales_.size ()) +
                                 " edge weight factors for the " +
                                 std::to_string (topology.edges ().rows ()) +
                                 " edges of the reference mesh");
    geometry->edge_weights.array () *= edge_scales_.array ();
  }
  geometry->offsets = topology.neighborOffsets ();
  geometry->neighbors = topology.neighbors ();
  const std::size_t half_edge_count = geometry->neighbors.size ();
  geometry->half_edge_weights.resize (half_edge_count);
  geometry->half_edges.resize (static_cast<Eigen::Index> (half_edge_count), 3);
  geometry->weighted_edge_sums = Vertices::Zero (n, 3);
  geometry->rest_left_vectors.resize (n);
  const Vertices& p = mesh.vertices ();
  for (int i = 0; i < n; ++i)
  {
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
    for (int k = geometry->offsets[i]; k < geometry->offsets[i + 1]; ++k)
    {
      const int j = geometry->neighbors[k];
      const double w = geometry->edge_weights[topology.neighborEdges ()[k]];
      const Eigen::RowVector3d e = p.row (i) - p.row (j);
      geometry->half_edge_weights[k] = w;
      geometry->half_edges.row (k) = e;
      geometry->weighted_edge_sums.row (i) += w * e;
      covariance += w * e.transpose () * e;
    }
    geometry->rest_left_vectors[i] = computeSignedSvd3 (covariance).u;
  }
  geometry_ = std::move (geometry);
  return *geometry_;
}

void
ArapDeformation::factorize ()
{
  if (factor_)
    return;
  const Geometry& geometry = prepareGeometry ();
  const TriangleMesh& mesh = *reference_;
  const MeshTopology& topology = mesh.topology ();
  const int n = mesh.vertexCount ();
  const double lambda = constraint_weight_;

  for (const int v : constraint_indices_)
    if (v >= n)
      throw KinematicsException ("ArapDeformation: constraint " + vertexText (v) +
                                 " is out of range (the reference mesh has " + std::to_string (n) +
                                 " vertices)");

  // A component with edges but no constraint could translate freely: refuse it.
  const std::vector<int>& component_of = topology.componentOf ();
  std::vector<char> component_constrained (topology.componentCount (), 0);
  for (const int v : constraint_indices_)
    component_constrained[component_of[v]] = 1;
  auto factor = std::make_shared<Factor> ();
  for (int v = 0; v < n; ++v)
  {
    if (component_constrained[component_of[v]])
      continue;
    if (topology.degree (v) > 0)
      throw KinematicsException (
          "ArapDeformation: the system is singular: connected component " +
          std::to_string (component_of[v]) + " (" +
          std::to_string (topology.componentSizes ()[component_of[v]]) + " vertices, e.g. " +
          vertexText (v) + ") has no constraint vertex, so nothing fixes its position");
    factor->free_vertices.push_back (v);
  }

  // L + lambda C, with identity rows for the free vertices.
  std::vector<Eigen::Triplet<double>> triplets;
  const Edges& edges = topology.edges ();
  triplets.reserve (4 * static_cast<std::size_t> (edges.rows ()) + constraint_indices_.size () +
                    factor->free_vertices.size ());
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
  {
    const int a = edges (e, 0);
    const int b = edges (e, 1);
    const double w = geometry.edge_weights[e];
    triplets.emplace_back (a, a, w);
    triplets.emplace_back (b, b, w);
    triplets.emplace_back (a, b, -w);
    triplets.emplace_back (b, a, -w);
  }
  for (std::size_t k = 0; k < constraint_indices_.size (); ++k)
    triplets.emplace_back (constraint_indices_[k], constraint_indices_[k],
                           lambda * constraint_weights_[k]);
  for (const int v : factor->free_vertices)
    triplets.emplace_back (v, v, 1.0);
  Eigen::SparseMatrix<double> matrix (n, n);
  matrix.setFromTriplets (triplets.begin (), triplets.end ());

  factor->ldlt.compute (matrix);
  ++factorization_count_;
  if (factor->ldlt.info () != Eigen::Success ||
      (n > 0 && !(factor->ldlt.vectorD ().minCoeff () > 0.0)))
    throw KinematicsException ("ArapDeformation: the system matrix is numerically singular "
                               "(check the constraint weights and the mesh for huge or "
                               "non-finite coordinates)");
  factor_ = std::move (factor);
}

void
ArapDeformation::checkTargets (const Vertices& targets) const
{
  if (targets.rows () != static_cast<Eigen::Index> (constraint_indices_.size ()))
    throw KinematicsException ("ArapDeformation: " + std::to_string (targets.rows ()) +
                               " targets for " + std::to_string (constraint_indices_.size ()) +
                               " constraint vertices");
  for (Eigen::Index k = 0; k < targets.rows (); ++k)
    if (!targets.row (k).allFinite ())
      throw KinematicsException ("ArapDeformation: the target of constraint " +
                                 vertexText (constraint_indices_[k]) + " is not finite");
}

void
ArapDeformation::deform (const Vertices& targets, Vertices& output)
{
  if (!reference_)
    throw KinematicsException ("ArapDeformation: no reference mesh (call setInputMesh first)");
  deform (targets, output, reference_->vertices ());
}

void
ArapDeformation::deform (const Vertices& targets, Vertices& output, const Vertices& guess)
{
  factorize ();
  checkTargets (targets);
  const int n = reference_->vertexCount ();
  if (guess.rows () != n)
    throw KinematicsException ("ArapDeformation: the initial guess has " +
                               std::to_string (guess.rows ()) + " rows for " + std::to_string (n) +
                               " vertices");
  if (!guess.allFinite ())
    throw KinematicsException ("ArapDeformation: the initial guess has a non-finite coordinate");

  // The part of the right-hand side that stays fixed over the iterations.
  Vertices fixed_rhs = Vertices::Zero (n, 3);
  for (std::size_t k = 0; k < constraint_indices_.size (); ++k)
    fixed_rhs.row (constraint_indices_[k]) =
        constraint_weight_ * constraint_weights_[k] * targets.row (static_cast<Eigen::Index> (k));
  for (const int v : factor_->free_vertices)
    fixed_rhs.row (v) = guess.row (v);

  Vertices positions = guess;
  Vertices rhs (n, 3), work (n, 3);
  const bool warm = warm_start_ && rotations_.size () == static_cast<std::size_t> (n);
  if (!warm)
  {
    rotations_.assign (n, Eigen::Matrix3d::Identity ());
    left_vectors_ = geometry_->rest_left_vectors;
  }
  energy_history_.clear ();
  energy_history_.reserve (iterations_);
  for (int iteration = 0; iteration < iterations_; ++iteration)
  {
    // The local step also yields E(p^k, R^k) of the previous iteration for free.
    const double arap = fitRotations (positions, rotations_, left_vectors_, warm || iteration > 0);
    if (iteration > 0 && energy_tracking_)
      energy_history_.push_back (arap + constraintEnergy (positions, targets));
    solveGlobalStep (fixed_rhs, positions, rhs, work);
  }
  if (energy_tracking_)
    energy_history_.push_back (arapEnergy (positions, rotations_) + constraintEnergy (positions, targets));
  output = std::move (positions);
}

double
ArapDeformation::fitRotations (const Vertices& positions, std::vector<Eigen::Matrix3d>& rotations,
                               std::vector<Eigen::Matrix3d>& left_vectors, bool refine) const
{
  const Geometry& s = *geometry_;
  const int n = static_cast<int> (positions.rows ());
  double energy = 0.0;
  for (int i = 0; i < n; ++i)
  {
    // Sorkine & Alexa (2007), local step: S_i = sum_j w_ij e_ij e'_ij^T, and the energy of the old
    // R_i.
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
    const Eigen::Matrix3d& old_rotation = rotations[i];
    const Eigen::RowVector3d pi = positions.row (i);
    double vertex_energy = 0.0;
    for (int k = s.offsets[i]; k < s.offsets[i + 1]; ++k)
    {
      const double w = s.half_edge_weights[k];
      const Eigen::Vector3d e = s.half_edges.row (k).transpose ();
      const Eigen::Vector3d deformed = (pi - positions.row (s.neighbors[k])).transpose ();
      covariance.noalias () += (w * e) * deformed.transpose ();
      if (energy_tracking_)
        vertex_energy += w * (deformed - old_rotation * e).squaredNorm ();
    }
    energy += 0.5 * vertex_energy;
    // R_i = V_i U_i^T with the reflection fix (implicit in the signed SVD). Later iterations
    // change S_i little: Newton steps from the previous R_i reach the same maximiser faster.
    if (refine && refineRotation (covariance, rotations[i]))
      continue;
    const SignedSvd3 svd = computeSignedSvd3 (covariance, left_vectors[i]);
    left_vectors[i] = svd.u;
    rotations[i].noalias () = svd.v * svd.u.transpose ();
  }
  return energy;
}

double
ArapDeformation::arapEnergy (const Vertices& positions,
                             const std::vector<Eigen::Matrix3d>& rotations) const
{
  const Geometry& s = *geometry_;
  double energy = 0.0;
  for (Eigen::Index i = 0; i < positions.rows (); ++i)
    for (int k = s.offsets[i]; k < s.offsets[i + 1]; ++k)
    {
      const Eigen::Vector3d deformed
          = (positions.row (i) - positions.row (s.neighbors[k])).transpose ();
      energy += 0.5 * s.half_edge_weights[k] *
                (deformed - rotations[i] * s.half_edges.row (k).transpose ()).squaredNorm ();
    }
  return energy;
}

double
ArapDeformation::constraintEnergy (const Vertices& positions, const Vertices& targets) const
{
  double energy = 0.0;
  for (std::size_t k = 0; k < constraint_indices_.size (); ++k)
    energy += constraint_weights_[k] *
              (positions.row (constraint_indices_[k]) - targets.row (static_cast<Eigen::Index> (k)))
                  .squaredNorm ();
  return constraint_weight_ * energy;
}

void
ArapDeformation::solveGlobalStep (const Vertices& fixed_rhs, Vertices& positions, Vertices& rhs,
                                  Vertices& work) const
{
  const Geometry& s = *geometry_;
  const Eigen::Index n = positions.rows ();
  // Sorkine & Alexa (2007), global step: b_i = sum_j w_ij / 2 (R_i + R_j) (p_i - p_j), plus the
  // constraints; R_i's share is R_i times the precomputed sum_j w_ij (p_i - p_j).
  for (Eigen::Index i = 0; i < n; ++i)
  {
    Eigen::Vector3d b = rotations_[i] * s.weighted_edge_sums.row (i).transpose ();
    for (int k = s.offsets[i]; k < s.offsets[i + 1]; ++k)
      b.noalias () += s.half_edge_weights[k]
                      * (rotations_[s.neighbors[k]] * s.half_edges.row (k).transpose ());
    rhs.row (i) = 0.5 * b.transpose () + fixed_rhs.row (i);
  }
  solveThreeColumns (factor_->ldlt, rhs, positions, work);
}

double
ArapDeformation::computeEnergy (const Vertices& positions, const Vertices& targets)
{
  const Geometry& geometry = prepareGeometry ();
  checkTargets (targets);
  for (const int v : constraint_indices_)
    if (v >= reference_->vertexCount ())
      throw KinematicsException ("ArapDeformation: constraint " + vertexText (v)
                                 + " is out of range");
  if (positions.rows () != reference_->vertexCount () || !positions.allFinite ())
    throw KinematicsException ("ArapDeformation: computeEnergy needs one finite position per "
                               "reference vertex");
  std::vector<Eigen::Matrix3d> rotations (positions.rows (), Eigen::Matrix3d::Identity ());
  std::vector<Eigen::Matrix3d> left_vectors = geometry.rest_left_vectors;
  fitRotations (positions, rotations, left_vectors, false);
  return arapEnergy (positions, rotations) + constraintEnergy (positions, targets);
}

Eigen::VectorXd
ArapDeformation::getEdgeWeights ()
{
  return prepareGeometry ().edge_weights;
}

}  // namespace kinematics
}  // namespace pcl
