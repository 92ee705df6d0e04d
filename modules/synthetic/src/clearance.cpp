#include "clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace detail {
namespace {

/** True when the limbs ending at joints a and b meet at a joint (siblings or parent and child). */
bool
shareJoint (const BodyModel& body, int a, int b)
{
  const int pa = body.joints[a].parent;
  const int pb = body.joints[b].parent;
  return pa == pb || pa == b || pb == a;
}

/** The joint where limbs a and b meet, or -1. */
int
sharedJoint (const BodyModel& body, int a, int b)
{
  const int pa = body.joints[a].parent;
  const int pb = body.joints[b].parent;
  if (pa == pb)
    return pa;
  if (pa == b)
    return b;
  if (pb == a)
    return a;
  return -1;
}

/** Radius of limb b at its end at joint j (one of its two joints). */
double
radiusAt (const BodyModel& body, int b, int j)
{
  return j == b ? body.joints[b].radii.back () : body.joints[b].radii.front ();
}

}  // namespace

ClearanceChecker::ClearanceChecker (const BodyModel& body, double clearance) : clearance_ (clearance)
{
  for (int j = 1; j < body.jointCount (); ++j)
  {
    const Eigen::Vector3d a = body.joints[body.joints[j].parent].rest_position;
    const Eigen::Vector3d b = body.joints[j].rest_position;
    const double thinnest = *std::min_element (body.joints[j].radii.begin (), body.joints[j].radii.end ());
    // Spheres at most half the thinnest radius apart cover the limb without gaps.
    const int count = std::max (2, static_cast<int> (std::ceil ((b - a).norm () / (0.5 * thinnest))) + 1);
    for (int s = 0; s < count; ++s)
    {
      const double t = static_cast<double> (s) / (count - 1);
      spheres_.push_back ({j, body.joints[j].parent, a + t * (b - a), body.boneRadius (j, t)});
    }
  }
  // A limb b bridges limbs a and c when it meets both; spheres of a and c that both come within
  // the clearance of b's end spheres where b meets them are where the three limbs blend
  // together, not a separate contact.
  struct Bridge
  {
    Eigen::Vector3d at_a, at_c;
    double reach_a, reach_c;
  };
  const int joints = body.jointCount ();
  std::vector<std::vector<Bridge>> bridges (static_cast<std::size_t> (joints * joints));
  for (int a = 1; a < joints; ++a)
    for (int c = 1; c < joints; ++c)
      for (int b = 1; b < joints && a != c; ++b)
      {
        if (b == a || b == c || shareJoint (body, a, c))
          continue;
        const int ja = sharedJoint (body, a, b);
        const int jc = sharedJoint (body, c, b);
        if (ja < 0 || jc < 0)
          continue;
        bridges[static_cast<std::size_t> (a * joints + c)].push_back (
            {body.joints[ja].rest_position, body.joints[jc].rest_position, radiusAt (body, b, ja) + clearance_,
             radiusAt (body, b, jc) + clearance_});
      }
  for (std::size_t u = 0; u < spheres_.size (); ++u)
    for (std::size_t v = u + 1; v < spheres_.size (); ++v)
    {
      const Sphere& s = spheres_[u];
      const Sphere& t = spheres_[v];
      if (s.joint == t.joint || shareJoint (body, s.joint, t.joint))
        continue;
      const double rest_gap = (s.rest_center - t.rest_center).norm () - s.radius - t.radius;
      if (rest_gap < clearance_)
        continue;
      bool bridged = false;
      for (const Bridge& bridge : bridges[static_cast<std::size_t> (s.joint * joints + t.joint)])
        bridged = bridged || ((s.rest_center - bridge.at_a).norm () <= bridge.reach_a + s.radius &&
                              (t.rest_center - bridge.at_c).norm () <= bridge.reach_c + t.radius);
      if (!bridged)
        pairs_.emplace_back (static_cast<int> (u), static_cast<int> (v));
    }
}

ClearanceChecker::Closest
ClearanceChecker::closest (const PosedBody& posed, const Zone* zone) const
{
  std::vector<Eigen::Vector3d> centers (spheres_.size ());
  for (std::size_t s = 0; s < spheres_.size (); ++s)
    centers[s] = posed.transforms[spheres_[s].frame] * spheres_[s].rest_center;
  Closest result{std::numeric_limits<double>::infinity (), -1, -1};
  for (const auto& pair : pairs_)
  {
    const Eigen::Vector3d& cu = centers[pair.first];
    const Eigen::Vector3d& cv = centers[pair.second];
    if (zone && (cu - zone->center).norm () < zone->radius && (cv - zone->center).norm () < zone->radius)
      continue;
    const double margin = (cu - cv).norm () - spheres_[pair.first].radius - spheres_[pair.second].radius - clearance_;
    if (margin < result.margin)
      result = {margin, spheres_[pair.first].joint, spheres_[pair.second].joint};
  }
  return result;
}

}  // namespace detail
}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
