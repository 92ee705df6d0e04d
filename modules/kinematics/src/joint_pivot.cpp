#include <pcl/kinematics/kinematics/joint_pivot.h>

#include <Eigen/Eigenvalues>

#include <cmath>

namespace pcl {
namespace kinematics {

Eigen::Vector3d
fitJointPivot (const std::vector<std::vector<RigidMotion>>& parts, const Eigen::Vector3d& prior,
               double min_relative_curvature)
{
  if (parts.size () < 2)
    return prior;
  // Normal equations N x = b of sum |D x + e|^2 with D = R_p - R_q, e = t_p - t_q.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero ();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero ();
  for (std::size_t p = 0; p < parts.size (); ++p)
    for (std::size_t q = p + 1; q < parts.size (); ++q)
      for (std::size_t f = 0; f < parts[p].size () && f < parts[q].size (); ++f)
      {
        const Eigen::Matrix3d d = parts[p][f].rotation - parts[q][f].rotation;
        const Eigen::Vector3d e = parts[p][f].translation - parts[q][f].translation;
        normal += d.transpose () * d;
        rhs -= d.transpose () * e;
      }
  // Solve in the eigenbasis of N, starting from the prior: a direction whose curvature is a
  // small fraction of the strongest one (a hinge's axis, where N's eigenvalue is 0 up to the
  // noise of the fitted motions) is set by that noise, not by the motion, and keeps the prior.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen (normal);
  const Eigen::Vector3d& curvature = eigen.eigenvalues ();  // ascending
  const Eigen::Vector3d residual = rhs - normal * prior;
  Eigen::Vector3d pivot = prior;
  for (int i = 0; i < 3; ++i)
    if (curvature[i] > 0.0 && curvature[i] >= min_relative_curvature * curvature[2])
      pivot += eigen.eigenvectors ().col (i) * (eigen.eigenvectors ().col (i).dot (residual) / curvature[i]);
  return pivot;
}

double
pivotResidual (const std::vector<std::vector<RigidMotion>>& parts, const Eigen::Vector3d& x)
{
  double sum = 0.0;
  int count = 0;
  for (std::size_t p = 0; p < parts.size (); ++p)
    for (std::size_t q = p + 1; q < parts.size (); ++q)
      for (std::size_t f = 0; f < parts[p].size () && f < parts[q].size (); ++f)
      {
        sum += (parts[p][f].apply (x) - parts[q][f].apply (x)).squaredNorm ();
        ++count;
      }
  return count > 0 ? std::sqrt (sum / count) : 0.0;
}

Eigen::Vector3d
pivotInFrame (const std::vector<std::vector<RigidMotion>>& parts, const Eigen::Vector3d& x, int f)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
  for (const std::vector<RigidMotion>& part : parts)
    sum += part[f].apply (x);
  return sum / static_cast<double> (parts.size ());
}

}  // namespace kinematics
}  // namespace pcl
