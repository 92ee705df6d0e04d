#include <pcl/kinematics/io/bvh_io.h>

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

/** A joint of the BVH hierarchy: it sits at skeleton joint \a joint and turns the bone to
  * skeleton joint \a child (-1: it turns nothing, as a joint of several children does, whose
  * bones each hang from a zero-length joint of their own).
  */
struct BvhNode
{
  std::string name;
  int joint = -1;
  int child = -1;
  int parent = -1;
  /** From the parent's origin, in the rest pose. */
  Eigen::Vector3d offset = Eigen::Vector3d::Zero ();
  std::vector<int> children;
  /** The child's offset when the child is a tip, which ends this joint as its End Site. */
  bool ends_at_tip = false;
  Eigen::Vector3d end_site = Eigen::Vector3d::Zero ();
};

/** BVH names are single tokens. */
std::string
tokenName (const std::string& name, int joint)
{
  std::string token = name.empty () ? "joint_" + std::to_string (joint) : name;
  for (char& c : token)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '{' || c == '}')
      c = '_';
  return token;
}

int
restFrame (const Skeleton& skeleton)
{
  for (int f = 0; f < skeleton.frameCount (); ++f)
  {
    bool known = true;
    for (const Skeleton::Position& p : skeleton.positions[f])
      known = known && p.has_value ();
    if (known)
      return f;
  }
  throw KinematicsException ("BVH: no frame of the skeleton has every joint's position, so there is no rest pose");
}

class HierarchyBuilder
{
public:
  HierarchyBuilder (const Skeleton& skeleton, int rest) : skeleton_ (skeleton), rest_ (skeleton.positions[rest]) {}

  std::vector<BvhNode>
  build ()
  {
    addJoint (skeleton_.root (), -1, Eigen::Vector3d::Zero ());
    return std::move (nodes_);
  }

private:
  Eigen::Vector3d
  restBone (int from, int to) const
  {
    return *rest_[to] - *rest_[from];
  }

  int
  addNode (BvhNode node)
  {
    const int index = static_cast<int> (nodes_.size ());
    if (node.parent >= 0)
      nodes_[node.parent].children.push_back (index);
    nodes_.push_back (std::move (node));
    return index;
  }

  /** Node \a at turns the bone to \a child: a tip ends it, any other joint hangs from it. */
  void
  hangChild (int at, int child)
  {
    const int from = nodes_[at].joint;
    nodes_[at].child = child;
    if (skeleton_.children (child).empty ())
    {
      nodes_[at].ends_at_tip = true;
      nodes_[at].end_site = restBone (from, child);
    }
    else
      addJoint (child, at, restBone (from, child));
  }

  void
  addJoint (int joint, int parent, const Eigen::Vector3d& offset)
  {
    BvhNode node;
    node.name = tokenName (skeleton_.joints[joint].name, joint);
    node.joint = joint;
    node.parent = parent;
    node.offset = offset;
    const int at = addNode (std::move (node));
    const std::vector<int> children = skeleton_.children (joint);
    if (children.size () == 1)
      hangChild (at, children[0]);
    else if (children.empty ())
      nodes_[at].ends_at_tip = true;  // a skeleton of one joint: an End Site at the joint itself
    else
      for (const int child : children)
      {
        BvhNode branch;
        branch.name = nodes_[at].name + "_to_" + tokenName (skeleton_.joints[child].name, child);
        branch.joint = joint;
        branch.parent = at;
        hangChild (addNode (std::move (branch)), child);
      }
  }

  const Skeleton& skeleton_;
  const std::vector<Skeleton::Position>& rest_;
  std::vector<BvhNode> nodes_;
};

/** Per node, its world rotation in frame \a f, moved on from \a previous (its rotations in a
  * neighbouring frame) by the least rotation that brings each bone onto its direction in f.
  */
std::vector<Eigen::Matrix3d>
worldRotations (const Skeleton& skeleton, const std::vector<BvhNode>& nodes, int f,
                const std::vector<Eigen::Matrix3d>& previous, const std::vector<Skeleton::Position>& rest)
{
  std::vector<Eigen::Matrix3d> world (nodes.size ());
  for (std::size_t n = 0; n < nodes.size (); ++n)  // parents come before their children
  {
    const BvhNode& node = nodes[n];
    const Eigen::Matrix3d inherited = node.parent >= 0 ? world[node.parent] : Eigen::Matrix3d::Identity ();
    if (node.child < 0)
    {
      world[n] = inherited;
      continue;
    }
    world[n] = previous[n];
    const Skeleton::Position& from = skeleton.positions[f][node.joint];
    const Skeleton::Position& to = skeleton.positions[f][node.child];
    if (!from || !to)
      continue;
    const Eigen::Vector3d now = *to - *from;
    const Eigen::Vector3d before = previous[n] * (*rest[node.child] - *rest[node.joint]);
    if (!(now.norm () > 0.0) || !(before.norm () > 0.0))
      continue;
    world[n] = Eigen::Quaterniond::FromTwoVectors (before, now).toRotationMatrix () * previous[n];
  }
  return world;
}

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
appendHierarchy (std::string& out, const std::vector<BvhNode>& nodes, int n, int depth)
{
  const std::string indent (static_cast<std::size_t> (depth), '\t');
  const BvhNode& node = nodes[n];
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

/** The nodes in the order of the file, which is the order of the channels in a frame. */
void
depthFirst (const std::vector<BvhNode>& nodes, int n, std::vector<int>& order)
{
  order.push_back (n);
  for (const int child : nodes[n].children)
    depthFirst (nodes, child, order);
}

}  // namespace

std::string
formatBvh (const Skeleton& skeleton, const BvhOptions& options)
{
  skeleton.validate ();
  if (!(options.frame_time > 0.0) || !std::isfinite (options.frame_time))
    throw KinematicsException ("BVH: the frame time must be a positive number of seconds, not "
                               + std::to_string (options.frame_time));
  if (skeleton.jointCount () == 0 || skeleton.frameCount () == 0)
    throw KinematicsException ("BVH: the skeleton has no joints or no frames");
  const int rest = restFrame (skeleton);
  const std::vector<Skeleton::Position>& rest_positions = skeleton.positions[rest];
  const std::vector<BvhNode> nodes = HierarchyBuilder (skeleton, rest).build ();
  std::vector<int> order;
  depthFirst (nodes, 0, order);

  // World rotations, outward in time from the rest frame (identity there); then each node's
  // rotation relative to its parent, as the channels want it.
  const int frames = skeleton.frameCount ();
  std::vector<std::vector<Eigen::Matrix3d>> world (static_cast<std::size_t> (frames));
  world[rest].assign (nodes.size (), Eigen::Matrix3d::Identity ());
  for (int f = rest + 1; f < frames; ++f)
    world[f] = worldRotations (skeleton, nodes, f, world[f - 1], rest_positions);
  for (int f = rest - 1; f >= 0; --f)
    world[f] = worldRotations (skeleton, nodes, f, world[f + 1], rest_positions);

  std::string out = "HIERARCHY\n";
  appendHierarchy (out, nodes, 0, 0);
  out += "MOTION\nFrames: " + std::to_string (frames) + "\nFrame Time: ";
  appendNumber (out, options.frame_time);
  out += "\n";
  const int root = skeleton.root ();
  Eigen::Vector3d root_position = *rest_positions[root];
  std::vector<Eigen::Vector3d> angles (nodes.size (), Eigen::Vector3d::Zero ());
  for (int f = 0; f < frames; ++f)
  {
    if (skeleton.positions[f][root])
      root_position = *skeleton.positions[f][root];
    std::string line;
    for (std::size_t i = 0; i < order.size (); ++i)
    {
      const int n = order[i];
      if (nodes[n].parent < 0)
        appendVector (line, root_position);
      const Eigen::Matrix3d parent = nodes[n].parent >= 0 ? world[f][nodes[n].parent] : Eigen::Matrix3d::Identity ();
      angles[n] = eulerZxy (parent.transpose () * world[f][n], angles[n]);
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
