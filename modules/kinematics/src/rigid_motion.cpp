#include <pcl/kinematics/kinematics/rigid_motion.h>

#include <pcl/kinematics/common/statistics.h>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>

namespace pcl {
namespace kinematics {
namespace {

/** Residual of one vertex for the sum-of-norms fit: the vertex, already moved by the starting
  * motion, rotated by a small correction (angle-axis, about the set's centroid) and translated.
  * Parameterising the correction rather than the whole rotation keeps the start at zero, where
  * angle-axis is best conditioned.
  */
struct MovedVertexResidual
{
  MovedVertexResidual (const Eigen::Vector3d& moved, const Eigen::Vector3d& target)
    : moved_ (moved), target_ (target)
  {}

  template <typename T>
  bool
  operator() (const T* const angle_axis, const T* const translation, T* residual) const
  {
    const T point[3] = {T (moved_.x ()), T (moved_.y ()), T (moved_.z ())};
    T rotated[3];
    ceres::AngleAxisRotatePoint (angle_axis, point, rotated);
    for (int i = 0; i < 3; ++i)
      residual[i] = rotated[i] + translation[i] - T (target_[i]);
    return true;
  }

  Eigen::Vector3d moved_;
  Eigen::Vector3d target_;
};

/** rho (s) = 2 (sqrt (s + eps^2) - eps): Ceres minimises 1/2 sum rho (||r||^2), which is then
  * sum (sqrt (||r||^2 + eps^2) - eps), the sum of norms smoothed within eps of a zero residual
  * (where the norm has no derivative).
  */
class SumOfNormsLoss : public ceres::LossFunction
{
public:
  explicit SumOfNormsLoss (double epsilon) : epsilon2_ (epsilon * epsilon), epsilon_ (epsilon) {}

  void
  Evaluate (double s, double rho[3]) const override
  {
    const double root = std::sqrt (s + epsilon2_);
    rho[0] = 2.0 * (root - epsilon_);
    rho[1] = 1.0 / root;
    rho[2] = -0.5 / (root * root * root);
  }

private:
  double epsilon2_;
  double epsilon_;
};

}  // namespace

PointPairMoments
pairMoments (const Vertices& from, const Vertices& to, const std::vector<int>& indices)
{
  PointPairMoments moments;
  for (int v : indices)
    moments.add (from.row (v).transpose (), to.row (v).transpose ());
  return moments;
}

RigidMotion
fitRigidMotion (const PointPairMoments& moments)
{
  RigidMotion motion;
  if (moments.count == 0)
    return motion;
  const double n = static_cast<double> (moments.count);
  const Eigen::Vector3d centroid_from = moments.sum_from / n;
  const Eigen::Vector3d centroid_to = moments.sum_to / n;
  // Cross-covariance about the centroids, H = sum (x - cx) (y - cy)^T.
  const Eigen::Matrix3d covariance
      = moments.sum_from_to - n * centroid_from * centroid_to.transpose ();
  if (moments.count >= 2 && covariance.norm () > 0.0)
  {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd (covariance,
                                                 Eigen::ComputeFullU | Eigen::ComputeFullV);
    // Kabsch: R = V diag (1, 1, sign det (V U^T)) U^T, never a reflection.
    Eigen::Matrix3d correction = Eigen::Matrix3d::Identity ();
    correction (2, 2)
        = (svd.matrixV () * svd.matrixU ().transpose ()).determinant () < 0.0 ? -1.0 : 1.0;
    motion.rotation = svd.matrixV () * correction * svd.matrixU ().transpose ();
  }
  motion.translation = centroid_to - motion.rotation * centroid_from;
  return motion;
}

RigidMotion
fitRigidMotion (const Vertices& from, const Vertices& to, const std::vector<int>& indices)
{
  return fitRigidMotion (pairMoments (from, to, indices));
}

RigidMotion
fitRigidMotionSumOfNorms (const Vertices& from, const Vertices& to, const std::vector<int>& indices,
                          const RigidMotion& start)
{
  if (indices.size () < 3)
    return start;
  // Rotate about the moved centroid so that rotation and translation corrections decouple.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero ();
  std::vector<Eigen::Vector3d> moved (indices.size ());
  for (std::size_t i = 0; i < indices.size (); ++i)
  {
    moved[i] = start.apply (from.row (indices[i]).transpose ());
    centroid += moved[i];
  }
  centroid /= static_cast<double> (indices.size ());
  double spread = 0.0;
  for (Eigen::Vector3d& m : moved)
  {
    m -= centroid;
    spread = std::max (spread, m.norm ());
  }
  const double start_cost = sumOfResidualNorms (start, from, to, indices);
  if (!(spread > 0.0) || !(start_cost > 0.0))
    return start;

  double angle_axis[3] = {0.0, 0.0, 0.0};
  double translation[3] = {centroid.x (), centroid.y (), centroid.z ()};
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem (problem_options);
  // Smoothing far below the mean residual, so the optimum is the sum of norms' own.
  SumOfNormsLoss loss (1e-6 * start_cost / static_cast<double> (indices.size ()) + 1e-12 * spread);
  for (std::size_t i = 0; i < indices.size (); ++i)
  {
    auto* cost = new ceres::AutoDiffCostFunction<MovedVertexResidual, 3, 3, 3> (
        new MovedVertexResidual (moved[i], to.row (indices[i]).transpose ()));
    problem.AddResidualBlock (cost, &loss, angle_axis, translation);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 50;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve (options, &problem, &summary);

  double correction[9];
  ceres::AngleAxisToRotationMatrix (angle_axis, correction);  // column major
  const Eigen::Matrix3d delta = Eigen::Map<const Eigen::Matrix3d> (correction);
  RigidMotion refined;
  // x -> delta (R0 x + T0 - c) + t
  refined.rotation = delta * start.rotation;
  refined.translation = delta * (start.translation - centroid)
                        + Eigen::Vector3d (translation[0], translation[1], translation[2]);
  return sumOfResidualNorms (refined, from, to, indices) < start_cost ? refined : start;
}

RigidMotion
fitRigidMotion (const Vertices& from, const Vertices& to, const std::vector<int>& indices,
                RigidFitMethod method)
{
  const RigidMotion least_squares = fitRigidMotion (from, to, indices);
  if (method == RigidFitMethod::LeastSquares)
    return least_squares;
  return fitRigidMotionSumOfNorms (from, to, indices, least_squares);
}

double
sumOfResidualNorms (const RigidMotion& motion, const Vertices& from, const Vertices& to,
                    const std::vector<int>& indices)
{
  double sum = 0.0;
  for (int v : indices)
    sum += (motion.apply (from.row (v).transpose ()) - to.row (v).transpose ()).norm ();
  return sum;
}

std::vector<RigidMotion>
areaMotions (const AlignedInterval& interval, const std::vector<int>& vertices)
{
  const Vertices& reference = interval.referenceMesh ().vertices ();
  std::vector<RigidMotion> motions;
  for (int f = 0; f < interval.frames.size (); ++f)
    motions.push_back (fitRigidMotion (reference, interval.frames[f].vertices (), vertices));
  return motions;
}

double
relativeTurn (const std::vector<RigidMotion>& a, const std::vector<RigidMotion>& b, double fraction)
{
  std::vector<double> angles;
  for (std::size_t f = 0; f < a.size () && f < b.size (); ++f)
    angles.push_back (Eigen::AngleAxisd (a[f].rotation.transpose () * b[f].rotation).angle ());
  return angles.empty () ? 0.0 : percentile (angles, fraction);
}

}  // namespace kinematics
}  // namespace pcl
