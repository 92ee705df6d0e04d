#pragma once

// Private to the synthetic module: keeps limbs that are apart in the rest pose apart in every
// frame, so that the extracted surface does not grow accidental handles.

#include <pcl/kinematics/synthetic/body_model.h>
#include <pcl/kinematics/synthetic/body_pose.h>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace detail {

/** \brief Approximates every limb by a chain of spheres along its bone and measures, per pose,
  * the smallest gap between spheres of limbs that neither share a joint nor touch in the rest
  * pose. Pairs already closer than the clearance at rest, and pairs that lie in the blobs where
  * a third limb meets both of theirs (the top of an upper arm and the top of the torso, both
  * at the clavicle), are where limbs blend by design and are not checked.
  */
class ClearanceChecker
{
public:
  /** \brief A zone where deliberate contact happens: pairs with both spheres inside it are not checked. */
  struct Zone
  {
    Eigen::Vector3d center = Eigen::Vector3d::Zero ();
    double radius = 0.0;
  };

  ClearanceChecker (const BodyModel& body, double clearance);

  /** \brief Smallest (gap - clearance) over the checked sphere pairs in \a posed; >= 0 means the
    * pose keeps the clearance. Pairs inside \a zone (when given) are skipped.
    */
  double
  margin (const PosedBody& posed, const Zone* zone = nullptr) const { return closest (posed, zone).margin; }

  /** \brief The checked pair of least margin. */
  struct Closest
  {
    double margin;
    int limb_a;  // joint at the end of the first limb, or -1 when no pair is checked
    int limb_b;
  };

  /** \brief The checked sphere pair of smallest (gap - clearance) in \a posed. */
  Closest
  closest (const PosedBody& posed, const Zone* zone = nullptr) const;

  /** \brief The clearance that is kept. */
  double
  clearance () const { return clearance_; }

private:
  struct Sphere
  {
    int joint;                    // the limb ends at this joint
    int frame;                    // the joint whose frame moves the limb (its parent)
    Eigen::Vector3d rest_center;  // centre in the rest pose
    double radius;
  };

  std::vector<Sphere> spheres_;
  std::vector<std::pair<int, int>> pairs_;
  double clearance_;
};

}  // namespace detail
}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
