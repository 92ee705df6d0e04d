#pragma once

// Scaffolding for the Step III tests: Step II's output as the generator gives it directly.

#include <pcl/kinematics/alignment/geodesic_aligner.h>
#include <pcl/kinematics/common/aligned_interval.h>
#include <pcl/kinematics/common/surface_denoiser.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>

#include <cstdint>
#include <limits>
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

/** As the pipeline sees it: frames re-triangulated independently (varying connectivity),
  * denoised where they are rough (SurfaceDenoiser's defaults, as kinematic_estimate does) and
  * aligned by Step II (GeodesicAligner) as one interval, its leaves found by Step II; each leaf's
  * tip joint is the ground-truth tip nearest it in the reference frame.
  */
inline Scenario
makeAlignedScenario (const std::string& preset, std::uint64_t seed, double noise, int frames = kFrames)
{
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset (preset);
  generator.setFrameCount (frames);
  generator.setSeed (seed);
  generator.setNoise (noise);
  generator.setResolution (kResolution);
  Scenario s;
  generator.generate (s.sequence);
  SurfaceDenoiser denoiser;
  denoiser.setInputSequence (std::make_shared<const MeshSequence> (s.sequence.frames));
  auto denoised = std::make_shared<MeshSequence> ();
  denoiser.denoise (*denoised);
  GeodesicAligner aligner;
  aligner.setInputSequence (denoised);
  std::vector<AlignedInterval> aligned;
  aligner.align (aligned);
  s.interval = std::make_shared<AlignedInterval> (std::move (aligned.at (0)));
  const Skeleton& gt = s.sequence.ground_truth;
  const int ref = s.interval->reference_frame;
  const TriangleMesh& reference = s.interval->frames[ref];
  for (const Leaf& leaf : s.interval->leaves)
  {
    int nearest = -1;
    double best = std::numeric_limits<double>::infinity ();
    for (int j = 0; j < gt.jointCount (); ++j)
      if (gt.joints[j].parent >= 0 && gt.children (j).empty ())
      {
        const double d = (*gt.positions[ref][j] - reference.vertex (leaf.reference_vertex)).norm ();
        if (d < best)
        {
          best = d;
          nearest = j;
        }
      }
    s.tip_joints.push_back (nearest);
  }
  return s;
}

}  // namespace testing
}  // namespace kinematics
}  // namespace pcl
