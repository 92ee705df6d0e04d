#include <pcl/kinematics/kinematics/joint_pivot.h>

#include <Eigen/Cholesky>

namespace pcl {
namespace kinematics {

Eigen::Vector3d
fitJointPivot (const std::vector<std::vector<RigidMotion>>& parts, const Eigen::Vector3d& prior,
               double prior_weight)
{
  if (parts.size () < 2)
    return prior;
  // Normal equations of sum |D x + e|^2 with D = R_p - R_q, e = t_p - t_q.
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
  // The prior's weight follows the data's scale (the squared rotation angles), plus a tiny
  // absolute term so that motionless parts give the prior instead of 0 / 0.
  const double weight = prior_weight * normal.trace () / 3.0 + 1e-12;
  normal += weight * Eigen::Matrix3d::Identity ();
  rhs += weight * prior;
  return normal.ldlt ().solve (rhs);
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
