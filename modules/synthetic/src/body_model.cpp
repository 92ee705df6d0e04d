#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/body_model.h>

#include "random.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace {

std::string
where (const BodyModel& body, int j)
{
  return "body '" + body.name + "': joint " + std::to_string (j) + " ('" + body.joints[j].name + "')";
}

/** The name without a "left_"/"right_" prefix, so that mirrored limbs share their factors. */
std::string
symmetryKey (const std::string& name)
{
  for (const char* prefix : {"left_", "right_"})
  {
    const std::string p (prefix);
    if (name.compare (0, p.size (), p) == 0)
      return name.substr (p.size ());
  }
  return name;
}

}  // namespace

int
BodyModel::findJoint (const std::string& joint_name) const
{
  for (int j = 0; j < jointCount (); ++j)
    if (joints[j].name == joint_name)
      return j;
  return -1;
}

int
BodyModel::joint (const std::string& joint_name) const
{
  const int j = findJoint (joint_name);
  if (j < 0)
    throw KinematicsException ("body '" + name + "' has no joint '" + joint_name + "'");
  return j;
}

std::vector<int>
BodyModel::children (int j) const
{
  std::vector<int> result;
  for (int c = 0; c < jointCount (); ++c)
    if (joints[c].parent == j)
      result.push_back (c);
  return result;
}

bool
BodyModel::isInSubtree (int j, int ancestor) const
{
  for (int current = j; current >= 0; current = joints[current].parent)
    if (current == ancestor)
      return true;
  return false;
}

double
BodyModel::boneLength (int j) const
{
  return (joints[j].rest_position - joints[joints[j].parent].rest_position).norm ();
}

double
BodyModel::boneRadius (int j, double t) const
{
  const std::vector<double>& radii = joints[j].radii;
  const double u = std::clamp (t, 0.0, 1.0) * static_cast<double> (radii.size () - 1);
  const std::size_t i = std::min (static_cast<std::size_t> (u), radii.size () - 2);
  const double f = u - static_cast<double> (i);
  return (1.0 - f) * radii[i] + f * radii[i + 1];
}

double
BodyModel::minimumRadius () const
{
  double result = std::numeric_limits<double>::infinity ();
  for (int j = 1; j < jointCount (); ++j)
    for (double r : joints[j].radii)
      result = std::min (result, r);
  return result;
}

int
BodyModel::dofCount () const
{
  int count = 0;
  for (const BodyJoint& j : joints)
    count += static_cast<int> (j.dofs.size ());
  return count;
}

void
BodyModel::validate () const
{
  if (jointCount () < 2)
    throw KinematicsException ("body '" + name + "' needs at least two joints (one limb)");
  if (joints[0].parent != -1)
    throw KinematicsException ("body '" + name + "': joint 0 must be the root (parent -1)");
  if (!(blend > 0.0) || !std::isfinite (blend))
    throw KinematicsException ("body '" + name + "': the blend radius must be positive");
  if (!(min_clearance >= 0.0) || !std::isfinite (min_clearance))
    throw KinematicsException ("body '" + name + "': min_clearance must be >= 0");
  if (!(up.norm () > 0.0) || !up.allFinite ())
    throw KinematicsException ("body '" + name + "': the up direction must be a non-zero vector");
  if (!(root_sway >= 0.0) || !(root_turn >= 0.0))
    throw KinematicsException ("body '" + name + "': root sway and turn must be >= 0");
  std::set<std::string> names;
  for (int j = 0; j < jointCount (); ++j)
  {
    const BodyJoint& joint = joints[j];
    if (joint.name.empty () || !names.insert (joint.name).second)
      throw KinematicsException (where (*this, j) + " needs a unique, non-empty name");
    if (!joint.rest_position.allFinite ())
      throw KinematicsException (where (*this, j) + " has a non-finite rest position");
    if (j > 0)
    {
      if (joint.parent < 0 || joint.parent >= j)
        throw KinematicsException (where (*this, j) + " must have a parent listed before it");
      if (!(boneLength (j) > 0.0))
        throw KinematicsException (where (*this, j) + " coincides with its parent");
      if (joint.radii.size () < 2)
        throw KinematicsException (where (*this, j) + " needs a radius profile of two or more values");
      for (double r : joint.radii)
        if (!(r > 0.0) || !std::isfinite (r))
          throw KinematicsException (where (*this, j) + " has a radius that is not positive");
    }
    for (const JointDof& dof : joint.dofs)
    {
      if (!(dof.axis.norm () > 0.0) || !dof.axis.allFinite ())
        throw KinematicsException (where (*this, j) + " has a degree of freedom with a zero axis");
      if (!(dof.lower <= dof.motion_lower && dof.motion_lower <= dof.motion_upper &&
            dof.motion_upper <= dof.upper))
        throw KinematicsException (where (*this, j) +
                                   ": a motion range must lie inside its limits (lower <= "
                                   "motion_lower <= motion_upper <= upper)");
    }
  }
  for (int j = 0; j < jointCount (); ++j)
    if (!joints[j].dofs.empty () && children (j).empty ())
      throw KinematicsException (where (*this, j) + " is a tip; tips have no degrees of freedom");
  for (const ContactTarget& contact : contacts)
  {
    const std::string what = "body '" + name + "': contact '" + contact.name + "' ";
    const auto valid = [&] (int j) { return j >= 0 && j < jointCount (); };
    if (!valid (contact.effector) || !children (contact.effector).empty ())
      throw KinematicsException (what + "needs a tip joint as effector");
    if (!valid (contact.chain_root) || !isInSubtree (contact.effector, contact.chain_root) ||
        contact.chain_root == contact.effector)
      throw KinematicsException (what + "needs a chain root above the effector");
    if (!valid (contact.target_bone) || contact.target_bone == 0 ||
        isInSubtree (joints[contact.target_bone].parent, contact.chain_root))
      throw KinematicsException (what + "needs a target limb that the chain does not move");
    if (!(contact.target_position >= 0.0 && contact.target_position <= 1.0))
      throw KinematicsException (what + "needs a target position in [0, 1]");
    if (!(contact.target_direction.norm () > 0.0) || !contact.target_direction.allFinite ())
      throw KinematicsException (what + "needs a non-zero target direction");
    if (!(contact.overlap > 0.0) || !std::isfinite (contact.overlap))
      throw KinematicsException (what + "needs a positive overlap");
    if (!contact.hint.empty () && static_cast<int> (contact.hint.size ()) != jointCount ())
      throw KinematicsException (what + "has a hint that is not one entry per joint");
    for (std::size_t j = 0; j < contact.hint.size (); ++j)
      if (!contact.hint[j].empty () && contact.hint[j].size () != joints[j].dofs.size ())
        throw KinematicsException (what + "has a hint with the wrong number of angles at joint " +
                                   std::to_string (j));
  }
}

BodyModel
varyProportions (const BodyModel& body, std::uint64_t seed, double amount)
{
  if (!(amount >= 0.0 && amount <= 0.2))
    throw KinematicsException ("the proportion variation must lie in [0, 0.2]");
  body.validate ();
  BodyModel varied = body;
  for (int j = 1; j < body.jointCount (); ++j)
  {
    detail::Random random (seed, "proportions/" + symmetryKey (body.joints[j].name));
    const double length_factor = 1.0 + amount * random.uniform (-1.0, 1.0);
    const double radius_factor = 1.0 + amount * random.uniform (-1.0, 1.0);
    const int p = body.joints[j].parent;
    varied.joints[j].rest_position =
        varied.joints[p].rest_position +
        length_factor * (body.joints[j].rest_position - body.joints[p].rest_position);
    for (double& r : varied.joints[j].radii)
      r *= radius_factor;
  }
  return varied;
}

}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
