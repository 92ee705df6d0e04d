#include <pcl/kinematics/alignment/arap_deformation.h>
#include <pcl/kinematics/common/rotation_fit.h>
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <thread>

using namespace pcl::kinematics;
using ::testing::HasSubstr;

namespace {

/** A proper rotation drawn uniformly from a seeded generator. */
Eigen::Matrix3d
randomRotation (std::mt19937& rng)
{
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q (normal (rng), normal (rng), normal (rng), normal (rng));
  return q.normalized ().toRotationMatrix ();
}

Vertices
transformed (const Vertices& points, const Eigen::Matrix3d& rotation,
             const Eigen::RowVector3d& shift)
{
  return (points * rotation.transpose ()).rowwise () + shift;
}

/** Rows \a indices of \a points. */
Vertices
rowsOf (const Vertices& points, const std::vector<int>& indices)
{
  Vertices out (static_cast<Eigen::Index> (indices.size ()), 3);
  for (std::size_t k = 0; k < indices.size (); ++k)
    out.row (static_cast<Eigen::Index> (k)) = points.row (indices[k]);
  return out;
}

std::vector<int>
allVertices (const TriangleMesh& mesh)
{
  std::vector<int> indices (mesh.vertexCount ());
  std::iota (indices.begin (), indices.end (), 0);
  return indices;
}

/** Two meshes side by side as one mesh with two components. */
TriangleMesh
concatenate (const TriangleMesh& a, const TriangleMesh& b, const Eigen::RowVector3d& shift)
{
  Vertices v (a.vertexCount () + b.vertexCount (), 3);
  v << a.vertices (), b.vertices ().rowwise () + shift;
  Faces f (a.faceCount () + b.faceCount (), 3);
  f << a.faces (), b.faces ().array () + a.vertexCount ();
  return TriangleMesh (v, f);
}

/** Mean of |l' - l| / l over the edges of the mesh. */
double
meanRelativeEdgeChange (const TriangleMesh& mesh, const Vertices& deformed)
{
  const Edges& edges = mesh.topology ().edges ();
  double sum = 0.0;
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
  {
    const double rest = mesh.edgeLengths ()[e];
    const double now = (deformed.row (edges (e, 0)) - deformed.row (edges (e, 1))).norm ();
    sum += std::abs (now - rest) / rest;
  }
  return sum / static_cast<double> (edges.rows ());
}

/** Bends the z axis of a cylinder of height h into an arc of total angle theta about the x
  * axis: the slice at height z is rotated by theta z / h about the line x-parallel through
  * (0, rho, 0), rho = h / theta.
  */
Eigen::RowVector3d
bend (const Eigen::RowVector3d& p, double height, double theta)
{
  const double rho = height / theta;
  const double phi = theta * p.z () / height;
  const Eigen::Vector2d radial (p.y () - rho, 0.0);  // (y, z) relative to the pivot at z = 0
  const Eigen::Vector2d moved = Eigen::Rotation2Dd (phi) * radial;
  return Eigen::RowVector3d (p.x (), rho + moved.x (), moved.y ());
}

/** A 3-long open cylinder whose two bottom rings stay and whose two top rings are bent by
  * \a theta as an arc would bend them: the handles and their targets. */
struct BentCylinder
{
  static constexpr double height = 3.0;
  TriangleMesh mesh;
  std::vector<int> handles;
  Vertices targets;
};

BentCylinder
bentCylinder (double theta)
{
  const int segments = 24;
  const int rings = 40;
  BentCylinder c;
  c.mesh = synthetic::makeOpenCylinder (0.25, BentCylinder::height, segments, rings);
  for (int r : {0, 1, rings - 1, rings})
    for (int s = 0; s < segments; ++s)
      c.handles.push_back (r * segments + s);
  c.targets.resize (static_cast<Eigen::Index> (c.handles.size ()), 3);
  for (std::size_t k = 0; k < c.handles.size (); ++k)
    c.targets.row (k) = bend (c.mesh.vertices ().row (c.handles[k]), BentCylinder::height, theta);
  return c;
}

}  // namespace

// --- rotation fit -------------------------------------------------------------------------

TEST (RotationFit, MatchesAReferenceSvdWithReflectionFix)
{
  std::mt19937 rng (20140611);
  std::uniform_real_distribution<double> uniform (-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial)
  {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i)
      a.data ()[i] = uniform (rng);
    if (trial % 4 == 1)
      a.col (2) = 0.3 * a.col (0) - 0.8 * a.col (1);  // rank 2 (flat one-ring)
    if (trial % 4 == 2)
      a = a.col (0) * a.col (1).transpose ();  // rank 1
    if (trial % 4 == 3)
    {
      // A nearly rigid neighbourhood: symmetric positive times a rotation, maybe reflected.
      const Eigen::Matrix3d c = a * a.transpose ();
      a = c * randomRotation (rng).transpose ();
      if (trial % 8 == 7)
        a.col (0) = -a.col (0);
    }
    const Eigen::Matrix3d guess = trial % 2 ? randomRotation (rng) : Eigen::Matrix3d::Identity ();
    const SignedSvd3 svd = computeSignedSvd3 (a, guess);
    EXPECT_NEAR (svd.u.determinant (), 1.0, 1e-12);
    EXPECT_NEAR (svd.v.determinant (), 1.0, 1e-12);
    EXPECT_LT ((svd.u * svd.singular_values.asDiagonal () * svd.v.transpose () - a).norm (),
               1e-10 * (1.0 + a.norm ()));
    EXPECT_GE (svd.singular_values[0], svd.singular_values[1] - 1e-12);
    EXPECT_GE (svd.singular_values[1], std::abs (svd.singular_values[2]) - 1e-12);

    const Eigen::Matrix3d r = fitRotation (a, guess);
    EXPECT_LT ((r * r.transpose () - Eigen::Matrix3d::Identity ()).norm (), 1e-12);
    EXPECT_NEAR (r.determinant (), 1.0, 1e-12);
    // The reference: Eigen's SVD, flipping the column of the smallest singular value.
    Eigen::JacobiSVD<Eigen::Matrix3d> reference (a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d u = reference.matrixU ();
    if ((reference.matrixV () * u.transpose ()).determinant () < 0.0)
      u.col (2) = -u.col (2);
    const Eigen::Matrix3d best = reference.matrixV () * u.transpose ();
    // Rank-deficient covariances have several optimal rotations: compare the objective.
    EXPECT_GE ((r * a).trace (), (best * a).trace () - 1e-10 * (1.0 + a.norm ())) << trial;
    if (trial % 4 == 0 || trial % 4 == 3)
    {
      EXPECT_LT ((r - best).norm (), 1e-8) << trial;
    }
  }
}

TEST (RotationFit, ZeroCovarianceGivesTheIdentity)
{
  EXPECT_TRUE (fitRotation (Eigen::Matrix3d::Zero ()).isIdentity (0.0));
}

TEST (RotationFit, NewtonRefinementReachesTheSvdOptimumOrSaysNo)
{
  std::mt19937 rng (99);
  std::uniform_real_distribution<double> uniform (-1.0, 1.0);
  std::uniform_real_distribution<double> angle (0.0, M_PI);
  int near_successes = 0, near_trials = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i)
      a.data ()[i] = uniform (rng);
    if (trial % 3 == 1)
      a = (a * a.transpose ()).eval () * randomRotation (rng).transpose ();  // nearly rigid
    if (trial % 3 == 2)
      a.col (2) = 0.5 * a.col (0) + 0.25 * a.col (1);  // rank 2: still a unique maximum
    const Eigen::Matrix3d best = fitRotation (a);
    // Guesses from a few degrees away up to anywhere on SO(3).
    const bool near = trial % 2 == 0;
    Eigen::Vector3d axis (uniform (rng), uniform (rng), uniform (rng));
    const double off = near ? 0.1 * angle (rng) : angle (rng);
    Eigen::Matrix3d r = Eigen::AngleAxisd (off, axis.normalized ()).toRotationMatrix () * best;
    const bool ok = refineRotation (a, r);
    if (ok)
    {
      EXPECT_LT ((r - best).norm (), 1e-9) << trial;
      EXPECT_LT ((r * r.transpose () - Eigen::Matrix3d::Identity ()).norm (), 1e-12);
      EXPECT_NEAR (r.determinant (), 1.0, 1e-12);
    }
    if (near)
    {
      ++near_trials;
      near_successes += ok;
    }
  }
  // From within 18 degrees it nearly always converges (it may decline ill-conditioned cases).
  EXPECT_GT (near_successes, 0.9 * near_trials);

  // A rank-one covariance has no unique maximum: refinement declines.
  const Eigen::Matrix3d rank_one
      = Eigen::Vector3d (1, 2, 3) * Eigen::Vector3d (0, 1, -1).transpose ();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity ();
  EXPECT_FALSE (refineRotation (rank_one, r));
}

// --- ARAP ---------------------------------------------------------------------------------

TEST (ArapDeformation, AllVerticesOnARigidCopyRecoverTheMotion)
{
  std::mt19937 rng (7);
  const std::vector<TriangleMesh> meshes = {synthetic::makeIcosphere (1.3, 3),
                                            synthetic::makeOpenCylinder (0.4, 2.0, 20, 16),
                                            synthetic::makeTorus (2.0, 0.6, 36, 14)};
  for (const auto weighting :
       {ArapDeformation::EdgeWeighting::Cotangent, ArapDeformation::EdgeWeighting::Uniform})
    for (const TriangleMesh& mesh : meshes)
    {
      const Eigen::Matrix3d rotation = randomRotation (rng);
      const Eigen::RowVector3d shift (0.7, -2.1, 3.4);
      const Vertices moved = transformed (mesh.vertices (), rotation, shift);

      ArapDeformation arap;
      arap.setInputMesh (std::make_shared<TriangleMesh> (mesh));
      arap.setEdgeWeighting (weighting);
      arap.setConstraintVertices (allVertices (mesh));
      // From the rest pose the local/global iteration converges linearly to the motion.
      arap.setIterations (30);
      Vertices output;
      arap.deform (moved, output);
      ASSERT_EQ (output.rows (), mesh.vertexCount ());
      EXPECT_LT ((output - moved).cwiseAbs ().maxCoeff (), 1e-6);
      for (const Eigen::Matrix3d& r : arap.getRotations ())
        EXPECT_LT ((r - rotation).norm (), 1e-6);
      EXPECT_LT (arap.getEnergy (), 1e-12);

      // Started from the targets themselves, the first local step already finds the motion.
      arap.setIterations (1);
      arap.deform (moved, output, moved);
      EXPECT_LT ((output - moved).cwiseAbs ().maxCoeff (), 1e-9);
    }
}

TEST (ArapDeformation, AFewRigidlyMovedConstraintsCarryTheWholeMesh)
{
  const TriangleMesh mesh = synthetic::makeIcosphere (1.0, 3);
  // Four spread-out vertices: the two poles of the first icosahedron axis and two others.
  const std::vector<int> handles = {0, 3, 7, 9};
  const Eigen::Matrix3d rotation
      = Eigen::AngleAxisd (0.6, Eigen::Vector3d (1, 2, 3).normalized ()).toRotationMatrix ();
  const Eigen::RowVector3d shift (0.3, 0.1, -0.2);
  const Vertices moved = transformed (mesh.vertices (), rotation, shift);

  ArapDeformation arap;
  arap.setInputMesh (std::make_shared<TriangleMesh> (mesh));
  arap.setConstraintVertices (handles);
  arap.setConstraintWeight (100.0);
  // Few handles make the iteration slow (linear convergence); the fixed point is what counts.
  arap.setIterations (400);
  Vertices output;
  arap.deform (rowsOf (moved, handles), output);
  // The rigid motion has zero energy, so it is the minimum the iteration converges to.
  EXPECT_LT ((output - moved).rowwise ().norm ().maxCoeff (), 1e-6);
}

TEST (ArapDeformation, BendingACylinderPreservesEdgeLengthsUnlikeLinearEditing)
{
  const double theta = M_PI / 2.0;
  const BentCylinder c = bentCylinder (theta);
  const TriangleMesh& mesh = c.mesh;
  const std::vector<int>& handles = c.handles;
  const Vertices& targets = c.targets;
  const double height = BentCylinder::height;

  ArapDeformation arap;
  arap.setInputMesh (std::make_shared<TriangleMesh> (mesh));
  arap.setConstraintVertices (handles);
  arap.setConstraintWeight (100.0);
  arap.setIterations (30);
  Vertices output;
  arap.deform (targets, output);

  // Naive Laplacian editing with the same weights: (L + lambda C) x = L p + lambda C t.
  const Eigen::VectorXd w = arap.getEdgeWeights ();
  const Edges& edges = mesh.topology ().edges ();
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
  {
    const int a = edges (e, 0), b = edges (e, 1);
    triplets.insert (triplets.end (), {{a, a, w[e]}, {b, b, w[e]}, {a, b, -w[e]}, {b, a, -w[e]}});
  }
  Eigen::SparseMatrix<double> laplacian (mesh.vertexCount (), mesh.vertexCount ());
  laplacian.setFromTriplets (triplets.begin (), triplets.end ());
  Eigen::MatrixXd rhs = laplacian * mesh.vertices ();
  Eigen::SparseMatrix<double> system = laplacian;
  for (std::size_t k = 0; k < handles.size (); ++k)
  {
    system.coeffRef (handles[k], handles[k]) += 100.0;
    rhs.row (handles[k]) += 100.0 * targets.row (k);
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> naive_solver (system);
  const Vertices naive = naive_solver.solve (rhs);

  // Bending a tube necessarily stretches its outer side and compresses its inner side; the
  // exact arc bend of the whole cylinder measures that unavoidable change.
  Vertices arc (mesh.vertexCount (), 3);
  for (int v = 0; v < mesh.vertexCount (); ++v)
    arc.row (v) = bend (mesh.vertices ().row (v), height, theta);
  const double arc_change = meanRelativeEdgeChange (mesh, arc);
  const double arap_change = meanRelativeEdgeChange (mesh, output);
  const double naive_change = meanRelativeEdgeChange (mesh, naive);
  EXPECT_LT (arap_change, 1.5 * arc_change) << "ARAP " << arap_change << ", arc " << arc_change;
  EXPECT_LT (arap_change, 0.5 * naive_change)
      << "ARAP " << arap_change << ", naive " << naive_change;
  // The handles are met.
  EXPECT_LT ((rowsOf (output, handles) - targets).rowwise ().norm ().maxCoeff (), 0.01 * height);

  // Both steps are minimisations: the energy never goes up, and it does come down.
  const std::vector<double>& energy = arap.getEnergyHistory ();
  ASSERT_EQ (energy.size (), 30u);
  for (std::size_t k = 1; k < energy.size (); ++k)
    EXPECT_LE (energy[k], energy[k - 1] * (1.0 + 1e-12)) << "iteration " << k;
  EXPECT_LT (energy.back (), 0.5 * energy.front ());
  // With its best rotations the output has at most the reported energy, far less than the
  // linear solution.
  const double output_energy = arap.computeEnergy (output, targets);
  EXPECT_LE (output_energy, energy.back () * (1.0 + 1e-12));
  EXPECT_LT (output_energy, 0.5 * arap.computeEnergy (naive, targets));
}

/** Angle (radians) between the tube's axis from ring \a a to ring \a b and from ring \a c to
  * ring \a d (the centroids of rings of \a segments vertices) in \a p. */
double
axisTurn (const Vertices& p, int segments, int a, int b, int c, int d)
{
  const auto centroid = [&] (int ring) -> Eigen::RowVector3d {
    return p.middleRows (ring * segments, segments).colwise ().mean ();
  };
  const Eigen::RowVector3d first = (centroid (b) - centroid (a)).normalized ();
  const Eigen::RowVector3d second = (centroid (d) - centroid (c)).normalized ();
  return std::acos (std::clamp (first.dot (second), -1.0, 1.0));
}

TEST (ArapDeformation, SoftEdgesTakeTheBendWhereTheyAre)
{
  // The tube of bentCylinder () with its bottom two rings fixed and its top two turned by 90
  // degrees about a hinge at mid-height, as a limb bends at its joint.
  const double theta = M_PI / 2.0;
  BentCylinder c = bentCylinder (theta);
  const auto mesh = std::make_shared<TriangleMesh> (c.mesh);
  const double hinge_height = 0.5 * BentCylinder::height;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd (theta, Eigen::Vector3d::UnitX ()).toRotationMatrix ();
  const Eigen::RowVector3d hinge (0.0, 0.0, hinge_height);
  for (std::size_t k = 0; k < c.handles.size (); ++k)
  {
    const Eigen::RowVector3d p = mesh->vertices ().row (c.handles[k]);
    c.targets.row (k) = p.z () < hinge_height ? p : hinge + (p - hinge) * turn.transpose ();
  }
  // A soft band round the hinge (rings 18-22 of 40).
  const Edges& edges = mesh->topology ().edges ();
  const auto nearHinge = [&] (int v) { return std::abs (mesh->vertices () (v, 2) - hinge_height) < 0.2; };
  Eigen::VectorXd scales = Eigen::VectorXd::Ones (edges.rows ());
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
    if (nearHinge (edges (e, 0)) && nearHinge (edges (e, 1)))
      scales[e] = 0.01;

  ArapDeformation arap;
  arap.setInputMesh (mesh);
  arap.setConstraintVertices (c.handles);
  arap.setConstraintWeight (100.0);
  arap.setIterations (300);
  Vertices uniform;
  arap.deform (c.targets, uniform);
  const Eigen::VectorXd unscaled_weights = arap.getEdgeWeights ();
  arap.setEdgeWeightScales (scales);
  EXPECT_FALSE (arap.isFactorized ());
  EXPECT_LT ((arap.getEdgeWeights () - unscaled_weights.cwiseProduct (scales)).norm (), 1e-12);
  Vertices soft;
  arap.deform (c.targets, soft);

  // Uniform stiffness spreads the bend along the tube: the two halves of rings 2-15, between
  // the fixed bottom and the band, turn against each other. The soft band takes the bend and
  // leaves them nearly straight.
  const double uniform_turn = axisTurn (uniform, 24, 2, 8, 9, 15);
  const double soft_turn = axisTurn (soft, 24, 2, 8, 9, 15);
  EXPECT_GT (uniform_turn, 0.02 * theta) << "uniform " << uniform_turn << ", soft " << soft_turn;
  EXPECT_LT (soft_turn, 0.5 * uniform_turn) << "uniform " << uniform_turn << ", soft " << soft_turn;
  EXPECT_LT ((rowsOf (soft, c.handles) - c.targets).rowwise ().norm ().maxCoeff (), 0.01 * BentCylinder::height);
}

TEST (ArapDeformation, ReusesOneFactorisationAcrossFramesAndIterations)
{
  const TriangleMesh mesh = synthetic::makeIcosphere (1.0, 2);
  ArapDeformation arap;
  arap.setInputMesh (std::make_shared<TriangleMesh> (mesh));
  arap.setConstraintVertices ({0, 5, 17, 40, 99});
  EXPECT_FALSE (arap.isFactorized ());
  EXPECT_EQ (arap.getFactorizationCount (), 0);
  std::mt19937 rng (3);
  std::normal_distribution<double> noise (0.0, 0.05);
  const Vertices rest = rowsOf (mesh.vertices (), arap.getConstraintVertices ());
  Vertices previous;
  for (int frame = 0; frame < 5; ++frame)
  {
    Vertices targets = rest;
    for (Eigen::Index i = 0; i < targets.size (); ++i)
      targets.data ()[i] += noise (rng);
    Vertices output;
    arap.deform (targets, output, frame == 0 ? mesh.vertices () : previous);
    previous = output;
  }
  EXPECT_EQ (arap.getFactorizationCount (), 1);
  arap.setIterations (3);  // does not touch the matrix
  Vertices output;
  arap.deform (rest, output);
  EXPECT_EQ (arap.getFactorizationCount (), 1);
  arap.setConstraintWeight (5.0);  // does
  arap.deform (rest, output);
  EXPECT_EQ (arap.getFactorizationCount (), 2);
  arap.setConstraintVertices ({1, 2, 3});
  arap.factorize ();
  arap.factorize ();
  EXPECT_EQ (arap.getFactorizationCount (), 3);
}

TEST (ArapDeformation, CopiesShareTheFactorisationAndDeformInParallel)
{
  const TriangleMesh mesh = synthetic::makeIcosphere (1.0, 3);
  ArapDeformation arap;
  arap.setInputMesh (std::make_shared<TriangleMesh> (mesh));
  arap.setConstraintVertices (allVertices (mesh));
  arap.factorize ();
  std::vector<Vertices> targets;
  for (int frame = 0; frame < 4; ++frame)
  {
    const Eigen::Matrix3d r
        = Eigen::AngleAxisd (0.3 * frame, Eigen::Vector3d::UnitX ()).toRotationMatrix ();
    Vertices t = transformed (mesh.vertices (), r, Eigen::RowVector3d::Zero ());
    t.col (2) *= 1.0 + 0.1 * frame;  // not rigid
    targets.push_back (t);
  }
  std::vector<Vertices> sequential (targets.size ()), parallel (targets.size ());
  for (std::size_t f = 0; f < targets.size (); ++f)
    arap.deform (targets[f], sequential[f]);

  std::vector<std::thread> workers;
  for (int w = 0; w < 2; ++w)
    workers.emplace_back ([&, w] {
      ArapDeformation copy = arap;
      for (std::size_t f = w; f < targets.size (); f += 2)
        copy.deform (targets[f], parallel[f]);
      EXPECT_EQ (copy.getFactorizationCount (), 1);
    });
  for (auto& worker : workers)
    worker.join ();
  for (std::size_t f = 0; f < targets.size (); ++f)
    EXPECT_EQ ((parallel[f] - sequential[f]).cwiseAbs ().maxCoeff (), 0.0) << "frame " << f;
  EXPECT_EQ (arap.getFactorizationCount (), 1);
}

TEST (ArapDeformation, ResultDoesNotDependOnEarlierCalls)
{
  const TriangleMesh mesh = synthetic::makeTorus (1.5, 0.5, 24, 12);
  const std::vector<int> handles = {0, 40, 100, 200};
  ArapDeformation first, second;
  for (ArapDeformation* a : {&first, &second})
  {
    a->setInputMesh (std::make_shared<TriangleMesh> (mesh));
    a->setConstraintVertices (handles);
  }
  Vertices targets = rowsOf (mesh.vertices (), handles);
  targets.row (0) += Eigen::RowVector3d (0.0, 0.0, 0.5);
  Vertices other = targets;
  other.row (2) -= Eigen::RowVector3d (0.4, 0.0, 0.0);
  Vertices a, b, scratch;
  first.deform (targets, a);
  second.deform (other, scratch);
  second.deform (targets, b);
  EXPECT_LT ((a - b).cwiseAbs ().maxCoeff (), 1e-12);
}

TEST (ArapDeformation, AWarmStartChangesNothingButTheStartingRotations)
{
  // Three warm-started calls of 10 iterations, each from the last output, retrace one call of
  // 30: the local step refits every rotation, the warm start only seeds it.
  const BentCylinder c = bentCylinder (M_PI / 2.0);
  const TriangleMesh& mesh = c.mesh;
  const Vertices& targets = c.targets;
  const double height = BentCylinder::height;
  ArapDeformation once;
  once.setInputMesh (std::make_shared<TriangleMesh> (mesh));
  once.setConstraintVertices (c.handles);
  once.setConstraintWeight (100.0);
  EXPECT_FALSE (once.getWarmStart ());
  ArapDeformation warm = once;
  once.setIterations (30);
  Vertices reference;
  once.deform (targets, reference);
  warm.setWarmStart (true);
  Vertices positions = mesh.vertices ();
  for (int call = 0; call < 3; ++call)
  {
    Vertices next;
    warm.deform (targets, next, positions);
    positions = std::move (next);
  }
  EXPECT_LT ((positions - reference).cwiseAbs ().maxCoeff (), 1e-9 * height);
  for (int v = 0; v < mesh.vertexCount (); ++v)
    EXPECT_LT ((warm.getRotations ()[v] - once.getRotations ()[v]).cwiseAbs ().maxCoeff (), 1e-8) << "vertex " << v;
}

TEST (ArapDeformation, EnergyTrackingOffChangesNothingButTheEnergies)
{
  const BentCylinder c = bentCylinder (M_PI / 2.0);
  ArapDeformation tracked;
  tracked.setInputMesh (std::make_shared<TriangleMesh> (c.mesh));
  tracked.setConstraintVertices (c.handles);
  tracked.setConstraintWeight (100.0);
  EXPECT_TRUE (tracked.getEnergyTracking ());
  ArapDeformation untracked = tracked;
  untracked.setEnergyTracking (false);
  Vertices with, without;
  tracked.deform (c.targets, with);
  untracked.deform (c.targets, without);
  EXPECT_EQ ((with - without).cwiseAbs ().maxCoeff (), 0.0);
  EXPECT_EQ (tracked.getEnergyHistory ().size (), static_cast<std::size_t> (tracked.getIterations ()));
  EXPECT_GT (tracked.getEnergy (), 0.0);
  EXPECT_TRUE (untracked.getEnergyHistory ().empty ());
  EXPECT_EQ (untracked.getEnergy (), 0.0);
}

TEST (ArapDeformation, SeparateComponentsFollowTheirOwnConstraints)
{
  const TriangleMesh one = synthetic::makeIcosphere (1.0, 2);
  const int n = one.vertexCount ();
  const TriangleMesh two = concatenate (one, one, Eigen::RowVector3d (4, 0, 0));
  const Eigen::Matrix3d ra = Eigen::AngleAxisd (0.4, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
  const Eigen::Matrix3d rb
      = Eigen::AngleAxisd (-0.9, Eigen::Vector3d::UnitX ()).toRotationMatrix ();
  Vertices expected (2 * n, 3);
  expected.topRows (n)
      = transformed (two.vertices ().topRows (n), ra, Eigen::RowVector3d (0, 1, 0));
  expected.bottomRows (n)
      = transformed (two.vertices ().bottomRows (n), rb, Eigen::RowVector3d (0, 0, 2));

  ArapDeformation arap;
  arap.setInputMesh (std::make_shared<TriangleMesh> (two));
  arap.setConstraintVertices (allVertices (two));
  Vertices output;
  arap.deform (expected, output);
  EXPECT_LT ((output - expected).cwiseAbs ().maxCoeff (), 1e-6);
}

TEST (ArapDeformation, AComponentWithoutConstraintsIsReported)
{
  const TriangleMesh one = synthetic::makeIcosphere (1.0, 1);
  const TriangleMesh two = concatenate (one, one, Eigen::RowVector3d (4, 0, 0));
  ArapDeformation arap;
  arap.setInputMesh (std::make_shared<TriangleMesh> (two));
  arap.setConstraintVertices ({0, 1, 2});  // all in the first sphere
  try
  {
    arap.factorize ();
    FAIL () << "expected an exception";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_THAT (e.what (), HasSubstr ("singular"));
    EXPECT_THAT (e.what (), HasSubstr ("component 1"));
  }
  EXPECT_FALSE (arap.isFactorized ());
  Vertices output;
  EXPECT_THROW (arap.deform (rowsOf (two.vertices (), {0, 1, 2}), output), KinematicsException);
}

TEST (ArapDeformation, IsolatedVerticesStayOrFollowTheirTarget)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 1);
  const int n = sphere.vertexCount ();
  Vertices v (n + 2, 3);
  v << sphere.vertices (), Eigen::RowVector3d (5, 5, 5), Eigen::RowVector3d (-5, 0, 0);
  const auto mesh = std::make_shared<TriangleMesh> (v, sphere.faces ());
  std::vector<int> handles = allVertices (sphere);
  handles.push_back (n + 1);  // the second isolated vertex is constrained, the first is not
  const Eigen::RowVector3d shift (1, 2, 3);
  Vertices targets = rowsOf (v, handles).rowwise () + shift;

  ArapDeformation arap;
  arap.setInputMesh (mesh);
  arap.setConstraintVertices (handles);
  Vertices output;
  arap.deform (targets, output);
  EXPECT_LT ((output.row (n + 1) - targets.row (n)).norm (), 1e-12);
  EXPECT_LT ((output.row (n) - v.row (n)).norm (), 1e-12);
  EXPECT_LT ((output.topRows (n) - targets.topRows (n)).cwiseAbs ().maxCoeff (), 1e-6);

  Vertices guess = v;
  guess.row (n) = Eigen::RowVector3d (9, 9, 9);
  arap.deform (targets, output, guess);
  EXPECT_LT ((output.row (n) - guess.row (n)).norm (), 1e-12);
}

TEST (ArapDeformation, ToleratesObtuseAndDegenerateTriangles)
{
  // A strip whose upper triangles are very obtuse, plus one zero-area (collinear) face.
  Vertices v (7, 3);
  v << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0.5, 0.02, 0, 1.5, 0.02, 0, 1, -1, 0, 3, 0, 0;
  Faces f (5, 3);
  f << 0, 1, 3, 1, 4, 3, 1, 2, 4, 0, 5, 1, 1, 2, 6;  // the last face is collinear
  const auto strip = std::make_shared<TriangleMesh> (v, f);
  ArapDeformation arap;
  arap.setInputMesh (strip);
  const Eigen::VectorXd w = arap.getEdgeWeights ();
  EXPECT_TRUE (w.allFinite ());
  EXPECT_GT (w.minCoeff (), 0.0);
  // Edge 0-1 faces a 175 degree angle and a 45 degree one: its cotangent sum is negative,
  // so it sits at the floor, as do the edges that only the collinear face has.
  const auto weightOf = [&] (int a, int b) {
    const Edges& edges = strip->topology ().edges ();
    for (Eigen::Index e = 0; e < edges.rows (); ++e)
      if (edges (e, 0) == std::min (a, b) && edges (e, 1) == std::max (a, b))
        return w[e];
    return -1.0;
  };
  EXPECT_LT (weightOf (0, 1), 1e-3 * w.maxCoeff ());
  EXPECT_LT (weightOf (1, 6), 1e-3 * w.maxCoeff ());
  EXPECT_LT (weightOf (2, 6), 1e-3 * w.maxCoeff ());
  EXPECT_GT (weightOf (1, 3), 1.0);  // opposite the sharp corner at 0: cot is large

  const Eigen::Matrix3d rotation
      = Eigen::AngleAxisd (1.0, Eigen::Vector3d::UnitY ()).toRotationMatrix ();
  const Vertices moved = transformed (v, rotation, Eigen::RowVector3d (0, 1, 0));
  arap.setConstraintVertices (allVertices (*strip));
  // Near-collinear one-rings leave rotations poorly determined: slow, but it gets there.
  arap.setIterations (1000);
  Vertices output;
  arap.deform (moved, output);
  EXPECT_TRUE (output.allFinite ());
  EXPECT_LT ((output - moved).rowwise ().norm ().maxCoeff (), 1e-6);

  // A sphere jittered along its surface until many triangles are obtuse.
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 3);
  std::mt19937 rng (17);
  std::normal_distribution<double> normal (0.0, 0.35 * sphere.edgeLengths ().mean ());
  Vertices jittered = sphere.vertices ();
  for (Eigen::Index i = 0; i < jittered.rows (); ++i)
  {
    Eigen::RowVector3d p
        = jittered.row (i) + Eigen::RowVector3d (normal (rng), normal (rng), normal (rng));
    jittered.row (i) = p.normalized ();
  }
  const auto rough = std::make_shared<TriangleMesh> (jittered, sphere.faces ());
  ArapDeformation rough_arap;
  rough_arap.setInputMesh (rough);
  const Eigen::VectorXd rough_weights = rough_arap.getEdgeWeights ();
  EXPECT_GT (rough_weights.minCoeff (), 0.0);
  const double floor_share =
      (rough_weights.array () < 1e-3 * rough_weights.mean ()).cast<double> ().mean ();
  EXPECT_GT (floor_share, 0.01) << "the jitter should have produced clamped edges";
  const Vertices rough_moved = transformed (jittered, rotation, Eigen::RowVector3d (2, 0, 0));
  rough_arap.setConstraintVertices (allVertices (*rough));
  rough_arap.setIterations (100);
  rough_arap.deform (rough_moved, output);
  EXPECT_LT ((output - rough_moved).rowwise ().norm ().maxCoeff (), 1e-6);
}

TEST (ArapDeformation, RejectsBadInput)
{
  {
    ArapDeformation arap;
    EXPECT_THROW (arap.setEdgeWeightScales (Eigen::VectorXd::Constant (3, 0.0)), KinematicsException);
    EXPECT_THROW (arap.setEdgeWeightScales (Eigen::VectorXd::Constant (3, std::nan (""))), KinematicsException);
    arap.setInputMesh (std::make_shared<TriangleMesh> (bentCylinder (1.0).mesh));
    arap.setEdgeWeightScales (Eigen::VectorXd::Ones (3));  // not one per edge
    EXPECT_THROW (arap.getEdgeWeights (), KinematicsException);
  }
  const auto mesh = std::make_shared<TriangleMesh> (synthetic::makeIcosphere (1.0, 1));
  ArapDeformation arap;
  Vertices output;
  EXPECT_THROW (arap.factorize (), KinematicsException);  // no mesh
  EXPECT_THROW (arap.setInputMesh (nullptr), KinematicsException);
  EXPECT_THROW (arap.setInputMesh (std::make_shared<TriangleMesh> ()), KinematicsException);
  arap.setInputMesh (mesh);
  EXPECT_THROW (arap.setConstraintVertices ({1, 2, 1}), KinematicsException);
  EXPECT_THROW (arap.setConstraintVertices ({1, -2}), KinematicsException);
  EXPECT_THROW (arap.setConstraintVertices ({1, 2}, {1.0}), KinematicsException);
  EXPECT_THROW (arap.setConstraintVertices ({1, 2}, {1.0, 0.0}), KinematicsException);
  EXPECT_THROW (arap.setConstraintWeight (-1.0), KinematicsException);
  EXPECT_THROW (arap.setIterations (0), KinematicsException);
  arap.setConstraintVertices ({1, 2, 1000});
  try
  {
    arap.factorize ();
    FAIL () << "expected an exception";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_THAT (e.what (), HasSubstr ("vertex 1000"));
  }
  arap.setConstraintVertices ({1, 2, 3});
  EXPECT_THROW (arap.deform (Vertices::Zero (2, 3), output), KinematicsException);
  Vertices targets = Vertices::Zero (3, 3);
  targets (1, 2) = std::nan ("");
  EXPECT_THROW (arap.deform (targets, output), KinematicsException);
  EXPECT_THROW (arap.deform (Vertices::Zero (3, 3), output, Vertices::Zero (5, 3)),
                KinematicsException);
}
