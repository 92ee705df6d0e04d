#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/body_pose.h>

namespace pcl {
namespace kinematics {
namespace synthetic {

BodyPose
restPose (const BodyModel& body)
{
  BodyPose pose;
  pose.angles.resize (body.joints.size ());
  for (std::size_t j = 0; j < body.joints.size (); ++j)
    pose.angles[j].assign (body.joints[j].dofs.size (), 0.0);
  return pose;
}

Eigen::Matrix3d
jointRotation (const BodyModel& body, const BodyPose& pose, int j)
{
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity ();
  const std::vector<JointDof>& dofs = body.joints[j].dofs;
  for (std::size_t k = 0; k < dofs.size (); ++k)
    rotation = rotation * Eigen::AngleAxisd (pose.angles[j][k], dofs[k].axis.normalized ()).toRotationMatrix ();
  return rotation;
}

PosedBody
poseBody (const BodyModel& body, const BodyPose& pose)
{
  const int n = body.jointCount ();
  if (static_cast<int> (pose.angles.size ()) != n)
    throw KinematicsException ("a pose of " + std::to_string (pose.angles.size ()) +
                               " joints does not fit body '" + body.name + "' of " +
                               std::to_string (n) + " joints");
  for (int j = 0; j < n; ++j)
    if (pose.angles[j].size () != body.joints[j].dofs.size ())
      throw KinematicsException ("the pose gives " + std::to_string (pose.angles[j].size ()) +
                                 " angles for joint '" + body.joints[j].name + "' of " +
                                 std::to_string (body.joints[j].dofs.size ()) + " degrees of freedom");
  PosedBody posed;
  posed.positions.resize (n);
  posed.transforms.resize (n);
  std::vector<Eigen::Matrix3d> rotation (n);
  for (int j = 0; j < n; ++j)
  {
    const BodyJoint& joint = body.joints[j];
    if (joint.parent < 0)
    {
      posed.positions[j] = joint.rest_position + pose.root_translation;
      rotation[j] = pose.root_rotation * jointRotation (body, pose, j);
    }
    else
    {
      const int p = joint.parent;
      // The limb p -> j is rigid in p's frame.
      posed.positions[j] = posed.positions[p] +
                           rotation[p] * (joint.rest_position - body.joints[p].rest_position);
      rotation[j] = rotation[p] * jointRotation (body, pose, j);
    }
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity ();
    transform.linear () = rotation[j];
    transform.translation () = posed.positions[j] - rotation[j] * joint.rest_position;
    posed.transforms[j] = transform;
  }
  return posed;
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
