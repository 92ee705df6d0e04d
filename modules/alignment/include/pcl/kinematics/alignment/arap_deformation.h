#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace pcl {
namespace kinematics {

/** \brief As-rigid-as-possible surface deformation (Sorkine & Alexa 2007) of a reference
  * mesh with soft positional constraints: Step II of Mukasa et al. (2014, section 5.3)
  * deforms the interval's reference mesh onto every other frame with the geodesic
  * correspondences as the constraints.
  *
  * The deformed positions p' and per-vertex rotations R minimise
  * \f[ E(p', R) = \sum_i \sum_{j \in N(i)} \frac{w_{ij}}{2}
  *     \| (p'_i - p'_j) - R_i (p_i - p_j) \|^2
  *   + \lambda \sum_{k} c_k \| p'_k - t_k \|^2 \f]
  * (p the reference positions, w the edge weights, k over the constraint vertices with
  * per-vertex weights c_k, targets t_k, and the global constraint weight lambda). Each
  * iteration fits every R_i to its one-ring covariance (local step: the Kabsch rotation by a
  * signed 3x3 SVD, reflection fix included; from the second iteration on, Newton steps from
  * the previous R_i reach the same maximiser faster and the SVD is the fallback, see
  * common/rotation_fit.h), then solves (L + lambda C) p' = b(R) + lambda C t (global step). The
  * system matrix depends only on the reference mesh, the edge weighting and the constraint
  * set, so it is factored once (sparse LDL^T with a fill-reducing ordering) and reused for
  * every target frame and every iteration: new targets change only the right-hand side.
  *
  * Both steps minimise E exactly over their variables, so E never increases from one
  * iteration to the next (getEnergyHistory()). The iteration converges linearly: with every
  * vertex constrained (dense correspondences, as in Step II) a handful of iterations settle
  * it, with a few handles far apart it takes hundreds; a guess close to the answer (for
  * example the targets themselves when every vertex has one) saves iterations.
  *
  * Edge weights: with EdgeWeighting::Cotangent (the default) w_ij = (cot alpha_ij +
  * cot beta_ij) / 2 over the valid faces at the edge. Each cotangent is bounded to
  * [-1e3, 1e3] (angles under 0.06 degrees) and zero-area faces add nothing; an edge whose sum
  * is negative (two obtuse opposite angles) or zero is raised to a floor of 1e-4 times the
  * mean positive weight. Non-negative weights keep L positive semi-definite, so both steps
  * are true minimisations, and the floor keeps every mesh edge in the system, so a connected
  * component stays connected. EdgeWeighting::Uniform uses w_ij = 1 for meshes whose
  * triangles are too poor for cotangents.
  *
  * Connected components are deformed jointly but independently; each component that has
  * edges needs at least one constraint vertex, else its position is undetermined and
  * factorize() throws. A vertex that no face uses moves to its target when constrained and
  * otherwise stays at its initial-guess position.
  *
  * One object must not be used from two threads at once; copies share the immutable
  * factorisation, so parallel frames each get a copy of one factored object.
  *
  * \code
  * pcl::kinematics::ArapDeformation arap;
  * arap.setInputMesh (reference);                  // TriangleMesh::ConstPtr
  * arap.setConstraintVertices (indices, weights);  // fixed for the reference
  * arap.setIterations (10);
  * for (const Vertices& targets : per_frame_targets)   // targets.row (k) for indices[k]
  * {
  *   Vertices deformed;
  *   arap.deform (targets, deformed);               // factors only the first time
  * }
  * \endcode
  */
class ArapDeformation
{
public:
  using Ptr = std::shared_ptr<ArapDeformation>;
  using ConstPtr = std::shared_ptr<const ArapDeformation>;

  /** \brief How the edges of the reference mesh are weighted in the ARAP energy. */
  enum class EdgeWeighting
  {
    /** Clamped cotangent weights (see the class description). */
    Cotangent,
    /** Every edge weighs 1. */
    Uniform
  };

  /** \brief An empty deformation: set a mesh and constraints before deform(). */
  ArapDeformation ();
  /** \brief Releases this object's share of the factorisation. */
  ~ArapDeformation ();
  /** \brief Copies the settings and shares the (immutable) factorisation: after factorize(),
    * one copy per thread deforms frames in parallel without factoring again.
    */
  ArapDeformation (const ArapDeformation& other);
  /** \brief Copies the settings and shares the (immutable) factorisation. */
  ArapDeformation&
  operator= (const ArapDeformation& other);
  /** \brief Moves the settings and the factorisation. */
  ArapDeformation (ArapDeformation&& other) noexcept;
  /** \brief Moves the settings and the factorisation. */
  ArapDeformation&
  operator= (ArapDeformation&& other) noexcept;

  /** \brief Sets the reference mesh (the rest shape). Invalidates the factorisation.
    * \throws KinematicsException when \a reference is null or has no vertices.
    */
  void
  setInputMesh (const TriangleMesh::ConstPtr& reference);

  /** \brief The reference mesh, or null. */
  const TriangleMesh::ConstPtr&
  getInputMesh () const { return reference_; }

  /** \brief Sets the constrained vertices and their weights c_k (default: all 1), in the
    * order in which deform() expects the targets. Invalidates the factorisation.
    * \param[in] indices distinct vertex indices of the reference mesh
    * \param[in] weights one positive finite weight per index, or empty for all 1
    * \throws KinematicsException on a duplicate or negative index, a size mismatch or a
    * weight that is not positive and finite (indices beyond the mesh are reported by
    * factorize()).
    */
  void
  setConstraintVertices (std::vector<int> indices, std::vector<double> weights = {});

  /** \brief The constrained vertices, in target order. */
  const std::vector<int>&
  getConstraintVertices () const { return constraint_indices_; }

  /** \brief The per-vertex constraint weights c_k. */
  const std::vector<double>&
  getConstraintVertexWeights () const { return constraint_weights_; }

  /** \brief Sets lambda, the weight of the constraint term against the ARAP term (default 1:
    * a constraint pulls its vertex about as hard as one unit of cotangent edge weight, so
    * with every vertex constrained the surface follows the targets closely and ARAP mainly
    * evens out their noise). Invalidates the factorisation.
    * \throws KinematicsException unless positive and finite.
    */
  void
  setConstraintWeight (double weight);

  /** \brief lambda (default 1). */
  double
  getConstraintWeight () const { return constraint_weight_; }

  /** \brief Sets the number of local/global iterations of each deform() call (default 10).
    * \throws KinematicsException when below 1.
    */
  void
  setIterations (int iterations);

  /** \brief Local/global iterations per deform() call (default 10). */
  int
  getIterations () const { return iterations_; }

  /** \brief When true, each deform() starts its local steps from the rotations the last
    * deform() ended with, instead of the identity (default false). Nothing else carries
    * over: the result is the same up to the convergence tolerance, and it comes sooner when
    * the calls deform similar shapes one after the other (a frame after its neighbour, or
    * closest-point rounds of one iteration each), because the rotations then need a Newton
    * step or two rather than an SVD.
    */
  void
  setWarmStart (bool warm_start) { warm_start_ = warm_start; }

  /** \brief Whether deform() starts from the last rotations (default false). */
  bool
  getWarmStart () const { return warm_start_; }

  /** \brief Whether deform() records the energy of each iteration (getEnergyHistory (),
    * getEnergy (); default true). A deformation whose caller reads no energy, such as
    * GeodesicAligner's closest-point rounds, saves a pass over the half-edges per call and a
    * product per half-edge in every local step; the positions are the same.
    */
  void
  setEnergyTracking (bool tracking) { energy_tracking_ = tracking; }

  /** \brief Whether deform() records the energies (default true). */
  bool
  getEnergyTracking () const { return energy_tracking_; }

  /** \brief Sets the edge weighting (default EdgeWeighting::Cotangent). Invalidates the
    * factorisation.
    */
  void
  setEdgeWeighting (EdgeWeighting weighting);

  /** \brief The edge weighting (default EdgeWeighting::Cotangent). */
  EdgeWeighting
  getEdgeWeighting () const { return weighting_; }

  /** \brief Sets one factor per edge of the reference topology's edges () that multiplies its
    * weight w_ij (empty, the default: all 1). Lower factors make the surface softer there:
    * GeodesicAligner lowers them where the surface bends, so that the reference bends at its
    * joints rather than along its rigid parts. Invalidates the factorisation.
    * \throws KinematicsException when a factor is not positive and finite (the edge count is
    * checked against the mesh by factorize () and getEdgeWeights ()).
    */
  void
  setEdgeWeightScales (Eigen::VectorXd scales);

  /** \brief The per-edge weight factors (empty: all 1). */
  const Eigen::VectorXd&
  getEdgeWeightScales () const { return edge_scales_; }

  /** \brief Builds and factors the system matrix now, unless it is up to date (deform()
    * does this on demand; calling it first separates the one-off cost from the per-frame one).
    * \throws KinematicsException when there is no mesh, a constraint index is out of range,
    * or a connected component with edges has no constraint (the system would be singular).
    */
  void
  factorize ();

  /** \brief True when the factorisation is up to date with the settings. */
  bool
  isFactorized () const;

  /** \brief How many times the system matrix has been factored by this object and the one
    * it was copied from (it stays at 1 across any number of deform() calls with the same
    * reference and constraint set).
    */
  int
  getFactorizationCount () const { return factorization_count_; }

  /** \brief Deforms the reference mesh towards \a targets starting from the reference
    * positions.
    * \param[in] targets one row per constraint vertex, in getConstraintVertices() order
    * \param[out] output the deformed positions, one row per reference vertex
    * \throws KinematicsException on a size mismatch or a non-finite target, and as factorize().
    */
  void
  deform (const Vertices& targets, Vertices& output);

  /** \brief Deforms the reference mesh towards \a targets starting from \a guess (for
    * example the previous frame's result). The first local step fits the rotations to the
    * guess, so a good guess saves iterations.
    * \param[in] targets one row per constraint vertex, in getConstraintVertices() order
    * \param[out] output the deformed positions, one row per reference vertex
    * \param[in] guess initial positions, one row per reference vertex
    * \throws KinematicsException on a size mismatch or a non-finite value, and as factorize().
    */
  void
  deform (const Vertices& targets, Vertices& output, const Vertices& guess);

  /** \brief E(p', R) after each iteration of the last deform() call (getIterations()
    * entries, non-increasing up to rounding; none with getEnergyTracking () off).
    */
  const std::vector<double>&
  getEnergyHistory () const { return energy_history_; }

  /** \brief E at the end of the last deform() call (0 before any call). */
  double
  getEnergy () const { return energy_history_.empty () ? 0.0 : energy_history_.back (); }

  /** \brief The per-vertex rotations R_i of the last global step of the last deform() call. */
  const std::vector<Eigen::Matrix3d>&
  getRotations () const { return rotations_; }

  /** \brief min over R of E(\a positions, R): the ARAP energy of a candidate deformation with
    * its best-fitting rotations, plus the constraint term against \a targets (no
    * factorisation needed).
    * \throws KinematicsException when there is no mesh, on a size mismatch or a non-finite
    * value.
    */
  double
  computeEnergy (const Vertices& positions, const Vertices& targets);

  /** \brief The weight of each edge of the reference topology's edges(), as used (after
    * clamping and the factors of setEdgeWeightScales (); no factorisation needed).
    * \throws KinematicsException when there is no mesh, or the factors are not one per edge.
    */
  Eigen::VectorXd
  getEdgeWeights ();

private:
  struct Geometry;
  struct Factor;

  /** Builds what depends on the reference and the edge weighting only, when missing. */
  const Geometry&
  prepareGeometry ();
  void
  checkTargets (const Vertices& targets) const;
  /** Local step: fits \a rotations to \a positions and returns the ARAP part of
    * E(positions, R) for the rotations held before the call (0 with energy tracking off). With \a refine, Newton steps
    * from the held rotations come first; the signed SVD (Jacobi sweeps started from
    * \a left_vectors, which are updated) does the rest.
    */
  double
  fitRotations (const Vertices& positions, std::vector<Eigen::Matrix3d>& rotations,
                std::vector<Eigen::Matrix3d>& left_vectors, bool refine) const;
  double
  arapEnergy (const Vertices& positions, const std::vector<Eigen::Matrix3d>& rotations) const;
  double
  constraintEnergy (const Vertices& positions, const Vertices& targets) const;
  void
  solveGlobalStep (const Vertices& fixed_rhs, Vertices& positions, Vertices& rhs,
                   Vertices& work) const;

  TriangleMesh::ConstPtr reference_;
  std::vector<int> constraint_indices_;
  std::vector<double> constraint_weights_;
  double constraint_weight_ = 1.0;
  int iterations_ = 10;
  bool warm_start_ = false;
  bool energy_tracking_ = true;
  EdgeWeighting weighting_ = EdgeWeighting::Cotangent;
  Eigen::VectorXd edge_scales_;
  int factorization_count_ = 0;
  std::shared_ptr<const Geometry> geometry_;
  std::shared_ptr<const Factor> factor_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<Eigen::Matrix3d> left_vectors_;
  std::vector<double> energy_history_;
};

}  // namespace kinematics
}  // namespace pcl
