// BVH export: the file is read back by a parser of its own here and its forward kinematics,
// composed from the channels with Eigen's angle-axis rotations (not the writer's code), must
// give the skeleton's joint positions back.

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/bvh_io.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace kinematics {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct ParsedNode
{
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero ();
  std::vector<std::string> channels;
  bool has_end_site = false;
  Eigen::Vector3d end_site = Eigen::Vector3d::Zero ();
};

struct ParsedBvh
{
  std::vector<ParsedNode> nodes;  // in file order, which is the channels' order
  int frames = 0;
  double frame_time = 0.0;
  std::vector<std::vector<double>> values;
};

/** Per frame, the world position of every node's origin and of every End Site. */
struct ForwardKinematics
{
  std::vector<std::vector<Eigen::Vector3d>> origins;
  std::vector<std::vector<Eigen::Vector3d>> end_sites;
};

Eigen::Vector3d
readVector (std::istream& in)
{
  Eigen::Vector3d v;
  in >> v[0] >> v[1] >> v[2];
  return v;
}

void
expectToken (std::istream& in, const std::string& expected)
{
  std::string token;
  in >> token;
  ASSERT_EQ (token, expected);
}

ParsedBvh
parseBvh (const std::string& text)
{
  ParsedBvh bvh;
  std::istringstream in (text);
  std::string token;
  in >> token;
  EXPECT_EQ (token, "HIERARCHY");
  std::vector<int> open;  // the node of each open brace (-1: an End Site)
  while (in >> token && token != "MOTION")
  {
    if (token == "ROOT" || token == "JOINT")
    {
      ParsedNode node;
      in >> node.name;
      for (auto it = open.rbegin (); it != open.rend (); ++it)
        if (*it >= 0)
        {
          node.parent = *it;
          break;
        }
      EXPECT_EQ (token == "ROOT", node.parent < 0) << node.name;
      expectToken (in, "{");
      expectToken (in, "OFFSET");
      node.offset = readVector (in);
      expectToken (in, "CHANNELS");
      int count = 0;
      in >> count;
      node.channels.resize (static_cast<std::size_t> (count));
      for (std::string& c : node.channels)
        in >> c;
      open.push_back (static_cast<int> (bvh.nodes.size ()));
      bvh.nodes.push_back (node);
    }
    else if (token == "End")
    {
      expectToken (in, "Site");
      expectToken (in, "{");
      expectToken (in, "OFFSET");
      ParsedNode& owner = bvh.nodes.at (static_cast<std::size_t> (open.back ()));
      EXPECT_FALSE (owner.has_end_site);
      owner.has_end_site = true;
      owner.end_site = readVector (in);
      expectToken (in, "}");
    }
    else if (token == "}")
      open.pop_back ();
    else
      ADD_FAILURE () << "unexpected token " << token;
  }
  EXPECT_TRUE (open.empty ());
  expectToken (in, "Frames:");
  in >> bvh.frames;
  expectToken (in, "Frame");
  expectToken (in, "Time:");
  in >> bvh.frame_time;
  std::size_t channels = 0;
  for (const ParsedNode& node : bvh.nodes)
    channels += node.channels.size ();
  for (int f = 0; f < bvh.frames; ++f)
  {
    std::vector<double> row (channels);
    for (double& v : row)
      EXPECT_TRUE (static_cast<bool> (in >> v)) << "frame " << f;
    bvh.values.push_back (row);
  }
  EXPECT_FALSE (static_cast<bool> (in >> token)) << "text after the last frame: " << token;
  return bvh;
}

ForwardKinematics
forwardKinematics (const ParsedBvh& bvh)
{
  ForwardKinematics fk;
  for (const std::vector<double>& row : bvh.values)
  {
    std::vector<Eigen::Isometry3d> world (bvh.nodes.size ());
    std::vector<Eigen::Vector3d> origins, ends;
    std::size_t next = 0;
    for (std::size_t n = 0; n < bvh.nodes.size (); ++n)
    {
      const ParsedNode& node = bvh.nodes[n];
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity ();
      local.translation () = node.offset;
      Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity ();
      for (const std::string& channel : node.channels)
      {
        const double v = row[next++];
        if (channel == "Xposition")
          local.translation ().x () += v;
        else if (channel == "Yposition")
          local.translation ().y () += v;
        else if (channel == "Zposition")
          local.translation ().z () += v;
        else
        {
          const Eigen::Vector3d axis = channel == "Xrotation"   ? Eigen::Vector3d::UnitX ()
                                       : channel == "Yrotation" ? Eigen::Vector3d::UnitY ()
                                                                : Eigen::Vector3d::UnitZ ();
          rotation = rotation * Eigen::AngleAxisd (v * kPi / 180.0, axis).toRotationMatrix ();
        }
      }
      local.linear () = rotation;
      world[n] = node.parent >= 0 ? world[static_cast<std::size_t> (node.parent)] * local : local;
      origins.push_back (world[n].translation ());
      if (node.has_end_site)
        ends.push_back (world[n] * node.end_site);
    }
    fk.origins.push_back (origins);
    fk.end_sites.push_back (ends);
  }
  return fk;
}

double
nearest (const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p)
{
  double best = std::numeric_limits<double>::infinity ();
  for (const Eigen::Vector3d& q : points)
    best = std::min (best, (q - p).norm ());
  return best;
}

/** Every known joint of every frame against the file: a joint with children at the origin of
  * the BVH joint of its name, a tip at an End Site. Returns the largest distance.
  */
double
largestJointError (const Skeleton& skeleton, const ParsedBvh& bvh)
{
  const ForwardKinematics fk = forwardKinematics (bvh);
  double largest = 0.0;
  for (int f = 0; f < skeleton.frameCount (); ++f)
    for (int j = 0; j < skeleton.jointCount (); ++j)
    {
      if (!skeleton.positions[f][j])
        continue;
      const Eigen::Vector3d& p = *skeleton.positions[f][j];
      if (skeleton.children (j).empty ())
      {
        largest = std::max (largest, nearest (fk.end_sites[f], p));
        continue;
      }
      int node = -1;
      for (std::size_t n = 0; n < bvh.nodes.size (); ++n)
        if (bvh.nodes[n].name == skeleton.joints[j].name)
          node = static_cast<int> (n);
      EXPECT_GE (node, 0) << skeleton.joints[j].name << " has no BVH joint";
      if (node >= 0)
        largest = std::max (largest, (fk.origins[f][node] - p).norm ());
    }
  return largest;
}

Skeleton
generatedSkeleton (const std::string& preset, std::uint64_t seed, int frames)
{
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset (preset);
  generator.setFrameCount (frames);
  generator.setSeed (seed);
  generator.setResolution (60);
  synthetic::SyntheticSequence sequence;
  generator.generate (sequence);
  return sequence.ground_truth;
}

/** A hand-made skeleton: a root with three children, one of them a chain of two bones. */
Skeleton
branchingSkeleton (int frames)
{
  Skeleton s;
  const std::vector<int> parents{-1, 0, 1, 0, 0};
  for (int j = 0; j < 5; ++j)
    s.joints.push_back ({j, "j" + std::to_string (j), parents[j]});
  for (int j = 1; j < 5; ++j)
    s.bones.push_back ({parents[j], j, 1.0});
  for (int f = 0; f < frames; ++f)
  {
    const double a = 0.3 * f, b = -0.2 * f;
    const Eigen::Vector3d root (0.1 * f, 0.0, 0.05 * f);
    const Eigen::Vector3d j1 = root + Eigen::Vector3d (std::cos (a), std::sin (a), 0.0);
    const Eigen::Vector3d j2 = j1 + Eigen::Vector3d (0.0, std::cos (b), std::sin (b));
    const Eigen::Vector3d j3 = root + Eigen::AngleAxisd (0.1 * f, Eigen::Vector3d::UnitX ()) * Eigen::Vector3d (0, 0, 1);
    const Eigen::Vector3d j4 = root + Eigen::Vector3d (-1.0, 0.0, 0.0);
    s.positions.push_back ({root, j1, j2, j3, j4});
  }
  return s;
}

TEST (BvhExport, ForwardKinematicsGivesBackEveryJointOfGeneratedBodies)
{
  for (const auto& [preset, seed] : std::vector<std::pair<std::string, std::uint64_t>>{{"human", 431}, {"quadruped", 432}, {"octopus", 433}})
  {
    const Skeleton skeleton = generatedSkeleton (preset, seed, 12);
    const ParsedBvh bvh = parseBvh (io::formatBvh (skeleton));
    ASSERT_EQ (bvh.frames, skeleton.frameCount ()) << preset;
    EXPECT_NEAR (bvh.frame_time, 1.0 / 30.0, 1e-9);
    int tips = 0, end_sites = 0;
    for (int j = 0; j < skeleton.jointCount (); ++j)
      tips += skeleton.children (j).empty ();
    for (const ParsedNode& node : bvh.nodes)
      end_sites += node.has_end_site;
    EXPECT_EQ (end_sites, tips) << preset;
    EXPECT_LT (largestJointError (skeleton, bvh), 1e-6) << preset;
  }
}

TEST (BvhExport, EveryChildOfABranchingJointTurnsOnItsOwn)
{
  const Skeleton skeleton = branchingSkeleton (20);
  const ParsedBvh bvh = parseBvh (io::formatBvh (skeleton, {0.04}));
  std::vector<std::string> names;
  for (const ParsedNode& node : bvh.nodes)
    names.push_back (node.name);
  // The root's three bones each hang from a zero-length joint; j1 turns the bone to j2, a tip.
  EXPECT_EQ (names, (std::vector<std::string>{"j0", "j0_to_j1", "j1", "j0_to_j3", "j0_to_j4"}));
  EXPECT_EQ (bvh.nodes[0].channels.size (), 6u);
  for (std::size_t n = 1; n < bvh.nodes.size (); ++n)
    EXPECT_EQ (bvh.nodes[n].channels, (std::vector<std::string>{"Zrotation", "Xrotation", "Yrotation"}));
  EXPECT_TRUE (bvh.nodes[0].offset.isZero ());
  EXPECT_TRUE (bvh.nodes[1].offset.isZero ());
  EXPECT_NEAR (bvh.frame_time, 0.04, 1e-12);
  EXPECT_LT (largestJointError (skeleton, bvh), 1e-7);
}

TEST (BvhExport, ASpinningBoneGivesAContinuousAngleCurve)
{
  // One bone turning 10 degrees a frame about the vertical, three whole turns.
  Skeleton s;
  s.joints = {{0, "base", -1}, {1, "tip", 0}};
  s.bones = {{0, 1, 1.0}};
  for (int f = 0; f < 108; ++f)
  {
    const double a = f * 10.0 * kPi / 180.0;
    s.positions.push_back ({Eigen::Vector3d::Zero (), Eigen::Vector3d (std::cos (a), std::sin (a), 0.0)});
  }
  const ParsedBvh bvh = parseBvh (io::formatBvh (s));
  ASSERT_EQ (bvh.values.size (), 108u);
  for (int f = 1; f < 108; ++f)
    EXPECT_NEAR (bvh.values[f][3] - bvh.values[f - 1][3], 10.0, 1e-6) << "frame " << f;  // Zrotation
  EXPECT_NEAR (bvh.values.back ()[3], 1070.0, 1e-6);
  EXPECT_LT (largestJointError (s, bvh), 1e-7);
}

TEST (BvhExport, UnknownPositionsKeepTheNeighbouringFrame)
{
  Skeleton s = branchingSkeleton (6);
  s.positions[0][2].reset ();  // j2 unknown in frame 0: the rest pose is frame 1
  s.positions[4][2].reset ();  // and in frame 4
  const ParsedBvh bvh = parseBvh (io::formatBvh (s));
  const ForwardKinematics fk = forwardKinematics (bvh);
  // The rest pose (frame 1) gives every offset; j2 is the End Site of j1.
  EXPECT_NEAR ((bvh.nodes[2].end_site - (*s.positions[1][2] - *s.positions[1][1])).norm (), 0.0, 1e-9);
  // Known joints stay exact; the bone to j2 keeps its turn against the bone before it (j0 -
  // j1) from frame 1 in frame 0 and from frame 3 in frame 4.
  EXPECT_LT (largestJointError (s, bvh), 1e-7);
  const auto bend = [] (const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    return std::acos (std::clamp ((b - a).normalized ().dot ((c - b).normalized ()), -1.0, 1.0));
  };
  const auto known = [&] (int f) { return bend (*s.positions[f][0], *s.positions[f][1], *s.positions[f][2]); };
  const auto written = [&] (int f) { return bend (fk.origins[f][0], fk.origins[f][2], fk.end_sites[f][0]); };
  EXPECT_GT (std::abs (known (1) - known (0 + 2)), 0.1) << "the test needs a bend that changes";
  EXPECT_NEAR (written (0), known (1), 1e-7);
  EXPECT_NEAR (written (4), known (3), 1e-7);
  EXPECT_NEAR ((fk.end_sites[0][0] - fk.origins[0][2]).norm (), (*s.positions[1][2] - *s.positions[1][1]).norm (), 1e-7);
}

TEST (BvhExport, RejectsWhatItCannotWrite)
{
  Skeleton s = branchingSkeleton (3);
  EXPECT_THROW (io::formatBvh (s, {0.0}), KinematicsException);
  EXPECT_THROW (io::formatBvh (s, {std::nan ("")}), KinematicsException);
  for (auto& frame : s.positions)
    frame[3].reset ();
  try
  {
    io::formatBvh (s);
    ADD_FAILURE () << "no frame has every joint: there is no rest pose";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("rest pose"), std::string::npos) << e.what ();
  }
  EXPECT_THROW (io::writeBvh ("/nonexistent-folder/skeleton.bvh", branchingSkeleton (3)), KinematicsException);
}

}  // namespace
}  // namespace kinematics
}  // namespace pcl
