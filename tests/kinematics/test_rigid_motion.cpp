#include <pcl/kinematics/kinematics/merge_error.h>
#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

using namespace pcl::kinematics;

namespace {

Vertices
randomCloud (int count, std::mt19937& random)
{
  std::uniform_real_distribution<double> uniform (-1.0, 1.0);
  Vertices points (count, 3);
  for (int i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c)
      points (i, c) = uniform (random) * (c == 0 ? 0.3 : 0.1);  // an elongated set, as a limb piece
  return points;
}

RigidMotion
randomMotion (std::mt19937& random)
{
  std::uniform_real_distribution<double> uniform (-1.0, 1.0);
  Eigen::Vector3d axis (uniform (random), uniform (random), uniform (random));
  RigidMotion motion;
  motion.rotation
      = Eigen::AngleAxisd (3.0 * uniform (random), axis.normalized ()).toRotationMatrix ();
  motion.translation = Eigen::Vector3d (uniform (random), uniform (random), uniform (random));
  return motion;
}

Vertices
moved (const Vertices& points, const RigidMotion& motion)
{
  Vertices out (points.rows (), 3);
  for (Eigen::Index i = 0; i < points.rows (); ++i)
    out.row (i) = motion.apply (points.row (i).transpose ()).transpose ();
  return out;
}

std::vector<int>
allOf (const Vertices& points)
{
  std::vector<int> indices (static_cast<std::size_t> (points.rows ()));
  std::iota (indices.begin (), indices.end (), 0);
  return indices;
}

double
rotationDifference (const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
  return Eigen::AngleAxisd (a.transpose () * b).angle ();
}

}  // namespace

TEST (RigidMotion, KabschRecoversSyntheticTransformsExactly)
{
  std::mt19937 random (20261213);
  for (int trial = 0; trial < 20; ++trial)
  {
    const Vertices from = randomCloud (50, random);
    const RigidMotion truth = randomMotion (random);
    const Vertices to = moved (from, truth);
    const RigidMotion fit = fitRigidMotion (from, to, allOf (from));
    EXPECT_LT (rotationDifference (fit.rotation, truth.rotation), 1e-10) << trial;
    EXPECT_LT ((fit.translation - truth.translation).norm (), 1e-10) << trial;
    EXPECT_NEAR (fit.rotation.determinant (), 1.0, 1e-12);
    EXPECT_LT (sumOfResidualNorms (fit, from, to, allOf (from)), 1e-9);
  }
}

TEST (RigidMotion, MomentsOfPartsAddUpToTheFitOfTheUnion)
{
  std::mt19937 random (7);
  const Vertices from = randomCloud (40, random);
  Vertices to = moved (from, randomMotion (random));
  to += 0.01 * Vertices::Random (to.rows (), 3);
  std::vector<int> first (20), second (20);
  std::iota (first.begin (), first.end (), 0);
  std::iota (second.begin (), second.end (), 20);
  PointPairMoments sum = pairMoments (from, to, first);
  sum += pairMoments (from, to, second);
  const RigidMotion parts = fitRigidMotion (sum);
  const RigidMotion whole = fitRigidMotion (from, to, allOf (from));
  EXPECT_LT (rotationDifference (parts.rotation, whole.rotation), 1e-9);
  EXPECT_LT ((parts.translation - whole.translation).norm (), 1e-9);
}

TEST (RigidMotion, NeverReturnsAReflection)
{
  // A planar set mirrored: the best orthogonal map is a reflection, the fit must stay proper.
  Vertices from (4, 3), to (4, 3);
  from << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  to = from;
  to.col (0) *= -1.0;
  to.col (2).setConstant (0.0);
  const RigidMotion fit = fitRigidMotion (from, to, allOf (from));
  EXPECT_NEAR (fit.rotation.determinant (), 1.0, 1e-12);
  EXPECT_LT ((fit.rotation * fit.rotation.transpose () - Eigen::Matrix3d::Identity ()).norm (),
             1e-12);
}

TEST (RigidMotion, DegenerateSetsGiveIdentityOrTranslation)
{
  Vertices from (1, 3), to (1, 3);
  from << 1, 2, 3;
  to << 2, 2, 5;
  const RigidMotion one = fitRigidMotion (from, to, {0});
  EXPECT_TRUE (one.rotation.isIdentity ());
  EXPECT_LT ((one.apply (from.row (0).transpose ()) - to.row (0).transpose ()).norm (), 1e-15);
  const RigidMotion none = fitRigidMotion (from, to, {});
  EXPECT_TRUE (none.rotation.isIdentity ());
  EXPECT_TRUE (none.translation.isZero ());
}

TEST (RigidMotion, CeresSumOfNormsAgreesWithKabschOnRigidAndGaussianData)
{
  std::mt19937 random (314);
  std::normal_distribution<double> gaussian (0.0, 0.005);
  for (int trial = 0; trial < 5; ++trial)
  {
    const Vertices from = randomCloud (60, random);
    const RigidMotion truth = randomMotion (random);
    Vertices to = moved (from, truth);
    // Noise-free: both are exact.
    const RigidMotion exact = fitRigidMotion (from, to, allOf (from), RigidFitMethod::SumOfNorms);
    EXPECT_LT (rotationDifference (exact.rotation, truth.rotation), 1e-8);
    EXPECT_LT ((exact.translation - truth.translation).norm (), 1e-8);
    // Gaussian noise: the two criteria differ a little; the sum of norms can only go down.
    for (Eigen::Index i = 0; i < to.rows (); ++i)
      for (int c = 0; c < 3; ++c)
        to (i, c) += gaussian (random);
    const RigidMotion kabsch = fitRigidMotion (from, to, allOf (from));
    const RigidMotion norms = fitRigidMotion (from, to, allOf (from), RigidFitMethod::SumOfNorms);
    EXPECT_LE (sumOfResidualNorms (norms, from, to, allOf (from)),
               sumOfResidualNorms (kabsch, from, to, allOf (from)));
    EXPECT_LT (rotationDifference (norms.rotation, kabsch.rotation), 0.02);
    EXPECT_LT ((norms.translation - kabsch.translation).norm (), 0.01);
  }
}

TEST (RigidMotion, CeresSumOfNormsResistsOutliersBetterThanKabsch)
{
  std::mt19937 random (99);
  const Vertices from = randomCloud (80, random);
  const RigidMotion truth = randomMotion (random);
  Vertices to = moved (from, truth);
  for (int i = 0; i < 8; ++i)  // 10% of the vertices thrown 0.3 away
    to.row (i * 10) += Eigen::RowVector3d (0.3, -0.2, 0.1);
  const RigidMotion kabsch = fitRigidMotion (from, to, allOf (from));
  const RigidMotion norms = fitRigidMotion (from, to, allOf (from), RigidFitMethod::SumOfNorms);
  const double kabsch_error = (kabsch.translation - truth.translation).norm () +
                              rotationDifference (kabsch.rotation, truth.rotation);
  const double norms_error = (norms.translation - truth.translation).norm () +
                             rotationDifference (norms.rotation, truth.rotation);
  EXPECT_LT (norms_error, 0.25 * kabsch_error) << kabsch_error << " vs " << norms_error;
}

TEST (MergeError, NoiseFloorMakesARigidNoiseFreeAnnulusMerge)
{
  // 0 / 0 without the floor; with it, exactly 1 (below any theta_r > 1).
  EXPECT_DOUBLE_EQ (mergeError (0.0, 0.0, 1e-6), 1.0);
  // Residuals far above the floor keep the paper's ratio.
  EXPECT_NEAR (mergeError (3.0, 1.0, 1e-9), 3.0, 1e-8);
  // A rounding-size self-error does not blow the ratio up.
  EXPECT_LT (mergeError (1e-12, 1e-15, 1e-6), 1.0 + 1e-5);
  EXPECT_DOUBLE_EQ (averagedMergeError ({}), 1.0);
  EXPECT_DOUBLE_EQ (averagedMergeError ({1.0, 2.0, 3.0}), 2.0);

  // Two halves of one rigidly moving body: cast-error of one under the other's motion is zero.
  std::mt19937 random (5);
  const Vertices from = randomCloud (40, random);
  const Vertices to = moved (from, randomMotion (random));
  std::vector<int> first (20), second (20);
  std::iota (first.begin (), first.end (), 0);
  std::iota (second.begin (), second.end (), 20);
  const RigidMotion own = fitRigidMotion (from, to, second);
  const RigidMotion other = fitRigidMotion (from, to, first);
  const double floor = 1e-4 * static_cast<double> (second.size ());
  EXPECT_NEAR (
      mergeError (castError (from, to, second, other), selfError (from, to, second, own), floor),
      1.0, 1e-6);
}
