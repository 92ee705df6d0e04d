#include <pcl/kinematics/io/bvh_io.h>

#include "skeleton_animation.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/text_file.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace {

/** Angles (z, x, y) in degrees with R = Rz (z) Rx (x) Ry (y), BVH's Zrotation Xrotation Yrotation,
  * each of z and y within 180 degrees of \a near (the frame before), so that curves stay
  * continuous.
  */
Eigen::Vector3d
eulerZxy (const Eigen::Matrix3d& r, const Eigen::Vector3d& near)
{
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  const double x = std::asin (std::clamp (r (2, 1), -1.0, 1.0));
  double z, y;
  if (std::hypot (r (0, 1), r (1, 1)) > 1e-12)
  {
    z = std::atan2 (-r (0, 1), r (1, 1));
    y = std::atan2 (-r (2, 0), r (2, 2));
  }
  else
  {
    // x = +-90 degrees: only z + y or z - y is defined; y takes 0.
    z = std::atan2 (r (1, 0), r (0, 0));
    y = 0.0;
  }
  Eigen::Vector3d angles (z * kDegrees, x * kDegrees, y * kDegrees);
  for (const int i : {0, 2})
    angles[i] += 360.0 * std::round ((near[i] - angles[i]) / 360.0);
  return angles;
}

void
appendNumber (std::string& out, double value)
{
  char text[32];
  std::snprintf (text, sizeof (text), "%.10g", value == 0.0 ? 0.0 : value);  // no "-0"
  out += text;
}

void
appendVector (std::string& out, const Eigen::Vector3d& v)
{
  for (int i = 0; i < 3; ++i)
  {
    out += ' ';
    appendNumber (out, v[i]);
  }
}

void
appendHierarchy (std::string& out, const std::vector<RigJoint>& nodes, int n, int depth)
{
  const std::string indent (static_cast<std::size_t> (depth), '\t');
  const RigJoint& node = nodes[n];
  out += indent + (node.parent < 0 ? "ROOT " : "JOINT ") + node.name + "\n" + indent + "{\n";
  out += indent + "\tOFFSET";
  appendVector (out, node.offset);
  out += "\n" + indent
         + (node.parent < 0 ? "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                            : "\tCHANNELS 3 Zrotation Xrotation Yrotation\n");
  for (const int child : node.children)
    appendHierarchy (out, nodes, child, depth + 1);
  if (node.ends_at_tip)
  {
    out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\tOFFSET";
    appendVector (out, node.end_site);
    out += "\n" + indent + "\t}\n";
  }
  out += indent + "}\n";
}

}  // namespace

std::string
formatBvh (const Skeleton& skeleton, const BvhOptions& options)
{
  const SkeletonAnimation animation = animateForExport (skeleton, options.frame_time, "BVH");
  const std::vector<RigJoint>& joints = animation.joints;
  std::string out = "HIERARCHY\n";
  appendHierarchy (out, joints, 0, 0);
  const int frames = skeleton.frameCount ();
  out += "MOTION\nFrames: " + std::to_string (frames) + "\nFrame Time: ";
  appendNumber (out, options.frame_time);
  out += "\n";
  // The joints are in depth-first order, the order of the file and so of a frame's channels.
  std::vector<Eigen::Vector3d> angles (joints.size (), Eigen::Vector3d::Zero ());
  for (int f = 0; f < frames; ++f)
  {
    std::string line;
    appendVector (line, animation.root_position[f]);
    for (std::size_t n = 0; n < joints.size (); ++n)
    {
      angles[n] = eulerZxy (animation.local[f][n], angles[n]);
      appendVector (line, angles[n]);
    }
    out += line.substr (1) + "\n";
  }
  return out;
}

void
writeBvh (const std::string& path, const Skeleton& skeleton, const BvhOptions& options)
{
  writeTextFile (path, formatBvh (skeleton, options));
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
