#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/skeleton.h>

namespace pcl {
namespace kinematics {

int
Skeleton::root () const
{
  for (const SkeletonJoint& joint : joints)
    if (joint.parent < 0)
      return joint.id;
  return -1;
}

int
Skeleton::degree (int j) const
{
  int count = 0;
  for (const SkeletonBone& bone : bones)
    count += (bone.parent == j) + (bone.child == j);
  return count;
}

std::vector<int>
Skeleton::children (int j) const
{
  std::vector<int> result;
  for (const SkeletonJoint& joint : joints)
    if (joint.parent == j)
      result.push_back (joint.id);
  return result;
}

void
Skeleton::validate () const
{
  const int n = jointCount ();
  int roots = 0;
  for (int j = 0; j < n; ++j)
  {
    if (joints[j].id != j)
      throw KinematicsException ("joint " + std::to_string (j) + " has id " +
                                 std::to_string (joints[j].id) + "; ids must equal the index");
    if (joints[j].parent < -1 || joints[j].parent >= n || joints[j].parent == j)
      throw KinematicsException ("joint " + std::to_string (j) + " has an invalid parent " +
                                 std::to_string (joints[j].parent));
    roots += joints[j].parent < 0;
  }
  if (n > 0 && roots != 1)
    throw KinematicsException ("the skeleton has " + std::to_string (roots) +
                               " roots; exactly one joint must have parent -1");
  // Following parents must end at the root: at most n steps from any joint.
  for (int j = 0; j < n; ++j)
  {
    int current = j;
    for (int steps = 0; current >= 0; ++steps)
    {
      if (steps > n)
        throw KinematicsException ("joint " + std::to_string (j) + " is on a parent cycle");
      current = joints[current].parent;
    }
  }
  for (const SkeletonBone& bone : bones)
  {
    if (bone.child < 0 || bone.child >= n || joints[bone.child].parent != bone.parent)
      throw KinematicsException ("bone " + std::to_string (bone.parent) + "-" +
                                 std::to_string (bone.child) + " does not link a joint to its parent");
    if (!(bone.length >= 0.0))
      throw KinematicsException ("bone to joint " + std::to_string (bone.child) +
                                 " has a negative or NaN length");
  }
  for (int f = 0; f < frameCount (); ++f)
  {
    if (static_cast<int> (positions[f].size ()) != n)
      throw KinematicsException ("frame " + std::to_string (f) + " has " +
                                 std::to_string (positions[f].size ()) + " positions for " +
                                 std::to_string (n) + " joints");
    for (int j = 0; j < n; ++j)
      if (positions[f][j] && !positions[f][j]->allFinite ())
        throw KinematicsException ("joint " + std::to_string (j) + " in frame " +
                                   std::to_string (f) + " has a non-finite position");
  }
  if (!intervals.empty () && !coversSequence (intervals, frameCount ()))
    throw KinematicsException ("the intervals do not cover frames 0.." +
                               std::to_string (frameCount () - 1) + " in order");
  if (!inferred.empty ())
  {
    if (static_cast<int> (inferred.size ()) != frameCount ())
      throw KinematicsException ("'inferred' has " + std::to_string (inferred.size ()) + " frames for " +
                                 std::to_string (frameCount ()));
    for (int f = 0; f < frameCount (); ++f)
    {
      if (static_cast<int> (inferred[f].size ()) != n)
        throw KinematicsException ("'inferred' has " + std::to_string (inferred[f].size ()) + " entries in frame " +
                                   std::to_string (f) + " for " + std::to_string (n) + " joints");
      for (int j = 0; j < n; ++j)
        if (inferred[f][j] && !positions[f][j])
          throw KinematicsException ("joint " + std::to_string (j) + " in frame " + std::to_string (f) +
                                     " is marked inferred but has no position");
    }
  }
  if (!articulated.empty () && static_cast<int> (articulated.size ()) != n)
    throw KinematicsException ("'articulated' has " + std::to_string (articulated.size ()) +
                               " entries for " + std::to_string (n) + " joints");
}

}  // namespace kinematics
}  // namespace pcl
