// libigl's rig formats: TGF skeletons and .Tmat bone transforms, and the ground truth of a
// posed rig built from them.

#include <pcl/kinematics/io/rig_io.h>

#include "text_parsing.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/text_file.h>

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

/** The numbers of one line, up to the first token that is not one. */
std::vector<double>
lineNumbers (std::string_view line)
{
  std::vector<double> numbers;
  const char* p = line.data ();
  const char* end = p + line.size ();
  for (p = detail::skipBlanks (p, end); p != end; p = detail::skipBlanks (p, end))
  {
    double value = 0.0;
    const char* next = detail::parseDouble (p, end, value);
    if (next == nullptr || (next != end && !detail::isBlank (*next)))
      break;
    numbers.push_back (value);
    p = next;
  }
  return numbers;
}

bool
isBlankLine (std::string_view line)
{
  return detail::skipBlanks (line.data (), line.data () + line.size ()) == line.data () + line.size ();
}

/** Checks that the bones form one tree over all joints, naming the first joint that breaks it. */
void
checkTree (const Rig& rig, const std::string& origin)
{
  const int joints = static_cast<int> (rig.joints.rows ());
  std::vector<int> parent (static_cast<std::size_t> (joints), -1);
  for (const auto& [a, c] : rig.bones)
  {
    if (a == c)
      throw KinematicsException ("bone from joint " + std::to_string (a + 1) + " to itself", origin);
    if (parent[c] >= 0)
      throw KinematicsException ("joint " + std::to_string (c + 1) + " has two parents (" + std::to_string (parent[c] + 1)
                                     + " and " + std::to_string (a + 1) + ")",
                                 origin);
    parent[c] = a;
  }
  int roots = 0;
  for (int j = 0; j < joints; ++j)
    roots += parent[j] < 0 ? 1 : 0;
  if (roots == 0)
    throw KinematicsException ("every joint has a parent: the bones make a cycle and there is no root", origin);
  if (roots > 1)
    throw KinematicsException ("the bones make " + std::to_string (roots) + " trees, not one", origin);
  // With one root and one parent per other joint, a joint that does not reach the root lies on
  // a cycle.
  for (int j = 0; j < joints; ++j)
  {
    int steps = 0;
    for (int k = j; parent[k] >= 0; k = parent[k])
      if (++steps > joints)
        throw KinematicsException ("the bones make a cycle through joint " + std::to_string (j + 1), origin);
  }
}

}  // namespace

Rig
parseTgf (const std::string& text, const std::string& origin)
{
  std::vector<Eigen::RowVector3d> joints;
  Rig rig;
  int section = 0;  // 0: joints, 1: bones, 2: after the closing '#'
  long long line_number = 0;
  std::size_t start = 0;
  while (start < text.size ())
  {
    std::size_t stop = text.find ('\n', start);
    if (stop == std::string::npos)
      stop = text.size ();
    const std::string_view line (text.data () + start, stop - start);
    start = stop + 1;
    ++line_number;
    const auto fail = [&] (const std::string& what) {
      throw KinematicsException (detail::lineLabel (line_number) + ": " + what, origin);
    };
    if (isBlankLine (line))
      continue;
    if (*detail::skipBlanks (line.data (), line.data () + line.size ()) == '#')
    {
      ++section;
      continue;
    }
    if (section >= 2)
      continue;  // libigl's optional third section (point handles), not part of the skeleton
    const std::vector<double> numbers = lineNumbers (line);
    if (section == 0)
    {
      if (numbers.size () < 4)
        fail ("a joint needs 'index x y z'");
      const Eigen::RowVector3d position (numbers[1], numbers[2], numbers[3]);
      if (!position.allFinite ())
        fail ("joint " + std::to_string (joints.size () + 1) + " has a coordinate that is not finite");
      joints.push_back (position);
      continue;
    }
    if (numbers.size () < 2)
      fail ("a bone needs 'parent child'");
    const auto joint = [&] (double value) {
      if (value != std::floor (value) || value < 1 || value > static_cast<double> (joints.size ()))
        fail ("joint index " + std::to_string (value) + " is not in 1.." + std::to_string (joints.size ()));
      return static_cast<int> (value) - 1;
    };
    rig.bones.emplace_back (joint (numbers[0]), joint (numbers[1]));
  }
  if (section == 0)
    throw KinematicsException ("no '#' line after the joints: not a TGF skeleton", origin);
  if (joints.empty () || rig.bones.empty ())
    throw KinematicsException ("a skeleton needs joints and at least one bone", origin);
  rig.joints.resize (static_cast<Eigen::Index> (joints.size ()), 3);
  for (std::size_t j = 0; j < joints.size (); ++j)
    rig.joints.row (static_cast<Eigen::Index> (j)) = joints[j];
  checkTree (rig, origin);
  return rig;
}

Rig
readTgf (const std::string& path)
{
  return parseTgf (readTextFile (path), path);
}

std::vector<BoneTransform>
parseBoneTransforms (const std::string& text, int bone_count, const std::string& origin)
{
  std::vector<double> numbers;
  const char* p = text.data ();
  const char* end = p + text.size ();
  for (; p != end; ++p)
  {
    if (detail::isSpace (*p))
      continue;
    double value = 0.0;
    const char* next = detail::parseDouble (p, end, value);
    if (next == nullptr || (next != end && !detail::isSpace (*next)))
      throw KinematicsException ("number " + std::to_string (numbers.size () + 1) + ": "
                                     + detail::quoteToken (p, end) + " is not a number",
                                 origin);
    if (!std::isfinite (value))
      throw KinematicsException ("number " + std::to_string (numbers.size () + 1) + " is not finite", origin);
    numbers.push_back (value);
    p = next - 1;
  }
  if (numbers.size () != 12 * static_cast<std::size_t> (bone_count))
    throw KinematicsException (std::to_string (numbers.size ()) + " numbers, expected 4 x 3 for each of the "
                                   + std::to_string (bone_count) + " bones (" + std::to_string (12 * bone_count) + ")",
                               origin);
  std::vector<BoneTransform> transforms (static_cast<std::size_t> (bone_count));
  for (int b = 0; b < bone_count; ++b)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 3; ++c)
        transforms[b] (r, c) = numbers[12 * b + 3 * r + c];
  return transforms;
}

std::vector<BoneTransform>
readBoneTransforms (const std::string& path, int bone_count)
{
  return parseBoneTransforms (readTextFile (path), bone_count, path);
}

Skeleton
posedRigSkeleton (const Rig& rig, const std::vector<std::vector<BoneTransform>>& poses, const std::string& source)
{
  const int joints = static_cast<int> (rig.joints.rows ());
  if (rig.bones.empty ())
    throw KinematicsException ("the rig has no bone");
  Skeleton skeleton;
  skeleton.source = source;
  std::vector<int> parent (static_cast<std::size_t> (joints), -1);
  for (const auto& [a, c] : rig.bones)
    parent[c] = a;
  for (int j = 0; j < joints; ++j)
    skeleton.joints.push_back ({j, "joint_" + std::to_string (j + 1), parent[j]});
  int root_bone = -1;
  for (std::size_t b = 0; b < rig.bones.size (); ++b)
  {
    const auto [a, c] = rig.bones[b];
    skeleton.bones.push_back ({a, c, (rig.joints.row (c) - rig.joints.row (a)).norm ()});
    if (root_bone < 0 && parent[a] < 0)
      root_bone = static_cast<int> (b);
  }
  const int root = rig.bones[root_bone].first;
  const auto carried = [&] (int joint, const BoneTransform& t) -> Eigen::Vector3d {
    return (rig.joints.row (joint).homogeneous () * t).transpose ();
  };
  for (std::size_t f = 0; f < poses.size (); ++f)
  {
    const std::vector<BoneTransform>& pose = poses[f];
    std::vector<Skeleton::Position> positions (static_cast<std::size_t> (joints));
    if (pose.empty ())
    {
      for (int j = 0; j < joints; ++j)
        positions[j] = rig.joints.row (j).transpose ();
    }
    else
    {
      if (pose.size () != rig.bones.size ())
        throw KinematicsException ("pose " + std::to_string (f) + " has " + std::to_string (pose.size ())
                                   + " bone transforms for " + std::to_string (rig.bones.size ()) + " bones");
      positions[root] = carried (root, pose[root_bone]);
      for (std::size_t b = 0; b < rig.bones.size (); ++b)
        positions[rig.bones[b].second] = carried (rig.bones[b].second, pose[b]);
    }
    skeleton.positions.push_back (std::move (positions));
  }
  if (!poses.empty ())
    skeleton.intervals.push_back ({0, static_cast<int> (poses.size ()) - 1});
  skeleton.validate ();
  return skeleton;
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
