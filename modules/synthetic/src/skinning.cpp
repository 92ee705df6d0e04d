#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/body_field.h>
#include <pcl/kinematics/synthetic/skinning.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace {

double
distanceToSegment (const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp ((p - a).dot (ab) / ab.squaredNorm (), 0.0, 1.0);
  return (p - (a + t * ab)).norm ();
}

}  // namespace

LinearBlendSkinning::LinearBlendSkinning (const BodyModel& body, const Vertices& rest_vertices, int influences)
  : rest_vertices_ (rest_vertices)
{
  body.validate ();
  if (influences < 1)
    throw KinematicsException ("linear blend skinning needs at least one influence per vertex");
  const PosedBody rest = poseBody (body, restPose (body));
  const BodyField field (body, rest);
  const int bones = field.boneCount ();
  for (int b = 0; b < bones; ++b)
    parent_of_bone_.push_back (body.joints[b + 1].parent);
  const int n = static_cast<int> (rest_vertices.rows ());
  weights_.resize (n);
  dominant_.resize (n);
  std::vector<std::pair<double, int>> distances (bones);
  for (int v = 0; v < n; ++v)
  {
    const Eigen::Vector3d p = rest_vertices.row (v).transpose ();
    for (int b = 0; b < bones; ++b)
      distances[b] = {field.boneDistance (b, p), b};
    std::sort (distances.begin (), distances.end ());
    const int nearest = distances[0].second;
    const double axis_distance =
        distanceToSegment (p, rest.positions[body.joints[nearest + 1].parent], rest.positions[nearest + 1]);
    const double sigma = std::max (0.3 * axis_distance, 1e-6);
    const int kept = std::min (influences, bones);
    double total = 0.0;
    for (int i = 0; i < kept; ++i)
    {
      const double w = std::exp (-(distances[i].first - distances[0].first) / sigma);
      weights_[v].emplace_back (distances[i].second, w);
      total += w;
    }
    for (auto& entry : weights_[v])
      entry.second /= total;
    dominant_[v] = nearest;
  }
}

Vertices
LinearBlendSkinning::deform (const PosedBody& posed) const
{
  if (posed.transforms.size () != parent_of_bone_.size () + 1)
    throw KinematicsException ("linear blend skinning: the pose has " + std::to_string (posed.transforms.size ()) +
                               " joints for a body of " + std::to_string (parent_of_bone_.size () + 1));
  Vertices result (rest_vertices_.rows (), 3);
  for (Eigen::Index v = 0; v < rest_vertices_.rows (); ++v)
  {
    const Eigen::Vector3d p = rest_vertices_.row (v).transpose ();
    Eigen::Vector3d q = Eigen::Vector3d::Zero ();
    for (const auto& [bone, weight] : weights_[static_cast<std::size_t> (v)])
      q += weight * (posed.transforms[parent_of_bone_[bone]] * p);
    result.row (v) = q.transpose ();
  }
  return result;
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
