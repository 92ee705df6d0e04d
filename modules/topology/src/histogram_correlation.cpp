#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/topology/histogram_correlation.h>

#include <cmath>

namespace pcl {
namespace kinematics {

double
histogramCorrelation (const Eigen::VectorXd& h1, const Eigen::VectorXd& h2)
{
  if (h1.size () != h2.size () || h1.size () == 0)
    throw KinematicsException ("histogram correlation of " + std::to_string (h1.size ()) + " and " +
                               std::to_string (h2.size ()) + " bins");
  // Eq. (2).
  const Eigen::ArrayXd a = h1.array () - h1.mean ();
  const Eigen::ArrayXd b = h2.array () - h2.mean ();
  const double covariance = (a * b).sum ();
  const double spread = std::sqrt (a.square ().sum () * b.square ().sum ());
  if (spread <= 0.0)
    return h1 == h2 ? 1.0 : 0.0;
  return covariance / spread;
}

}  // namespace kinematics
}  // namespace pcl
