#pragma once

// Scaffolding for the Step III tests: Step II's output as the generator gives it directly.

#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace testing {

// ~7,000 vertices (human, quadruped) and ~11,000 (octopus), 24 frames: about 1 s in all.
constexpr int kFrames = 24;
constexpr int kResolution = 96;

/** Scaffolding, not library code: Step II's output as the generator can give it directly. With
  * fixed connectivity all frames share the reference topology, and the leaves are the surface
  * vertices nearest the ground-truth tip joints of the middle frame.
  */
struct Scenario
{
  synthetic::SyntheticSequence sequence;
  AlignedInterval::Ptr interval;
  std::vector<int> tip_joints;  // tip_joints[l]: the joint of leaf l
};

inline int
nearestVertex (const TriangleMesh& mesh, const Eigen::Vector3d& p)
{
  Eigen::Index best = 0;
  (mesh.vertices ().rowwise () - p.transpose ()).rowwise ().squaredNorm ().minCoeff (&best);
  return static_cast<int> (best);
}

inline Scenario
makeScenario (const std::string& preset, std::uint64_t seed, double noise, int frames = kFrames)
{
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset (preset);
  generator.setFrameCount (frames);
  generator.setSeed (seed);
  generator.setNoise (noise);
  generator.setFixedConnectivity (true);
  generator.setResolution (kResolution);
  Scenario s;
  generator.generate (s.sequence);
  auto interval = std::make_shared<AlignedInterval> ();
  interval->interval = Interval{0, frames - 1};
  interval->reference_frame = frames / 2;
  interval->frames = s.sequence.frames;
  interval->deformed = false;
  const Skeleton& gt = s.sequence.ground_truth;
  const TriangleMesh& reference = interval->frames[interval->reference_frame];
  for (int j = 0; j < gt.jointCount (); ++j)
  {
    if (gt.joints[j].parent < 0 || !gt.children (j).empty ())
      continue;
    Leaf leaf;
    leaf.reference_vertex = nearestVertex (reference, *gt.positions[interval->reference_frame][j]);
    leaf.track.assign (frames, leaf.reference_vertex);
    interval->leaves.push_back (leaf);
    s.tip_joints.push_back (j);
  }
  s.interval = interval;
  return s;
}

}  // namespace testing
}  // namespace kinematics
}  // namespace pcl
