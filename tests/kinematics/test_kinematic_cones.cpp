#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/kinematics/annulus_clustering.h>
#include <pcl/kinematics/kinematics/kinematic_cone_estimator.h>
#include <pcl/kinematics/kinematics/kinematic_estimator.h>

#include "scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace pcl::kinematics;
using namespace pcl::kinematics::synthetic;

namespace {

using pcl::kinematics::testing::kFrames;
using pcl::kinematics::testing::makeAlignedScenario;
using pcl::kinematics::testing::makeScenario;
using pcl::kinematics::testing::nearestVertex;
using pcl::kinematics::testing::Scenario;

/** The settings these tests recommend for 24-frame intervals of LBS-skinned bodies, chosen on
  * seeds 41-46 (not the seeds below): annuli of 1/40 (1/25 leaves 2-3 annuli per quadruped leg
  * segment, too few for a rigid cluster between two joints), frames 4 apart (consecutive
  * frames move less than the 0.005 noise), a 1e-3 noise floor and the two-way seed test.
  */
void
configure (KinematicConeEstimator& estimator)
{
  estimator.setAnnulusWidthFraction (1.0 / 40.0);
  estimator.setFrameStep (4);
  estimator.setNoiseFloor (1e-3);
  estimator.setSymmetricSeedTest (true);
}

Eigen::Vector3d
centroid (const TriangleMesh& mesh, const std::vector<int>& vertices)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
  for (int v : vertices)
    sum += mesh.vertex (v);
  return sum / static_cast<double> (vertices.size ());
}

/** The two accuracy bars of issue 5, measured on one result. */
struct Score
{
  int outside = 0;         // articulated limb joints beyond the end of their cone
  int joints = 0;          // articulated joints inside the span of their limb's cone
  int joints_found = 0;    // of which inside a non-rigid area or within 2% of the diagonal of one
  int non_rigid = 0;       // non-rigid areas
  int non_rigid_near = 0;  // of which within 3% of the diagonal of a true joint
  double worst_joint = 0.0;      // largest joint-to-nearest-non-rigid-centroid distance / diagonal
  double worst_non_rigid = 0.0;  // largest non-rigid-centroid-to-nearest-joint distance / diagonal
  std::string misses;
};

Score
score (const Scenario& s, const KinematicConeResult& result)
{
  const Skeleton& gt = s.sequence.ground_truth;
  const int ref = s.interval->reference_frame;
  const TriangleMesh& mesh = s.interval->frames[ref];
  const double diagonal = *gt.bbox_diagonal;
  Score out;
  std::ostringstream misses;
  const IntervalCones& cones = result.intervals.at (0);
  for (std::size_t c = 0; c < cones.cones.size (); ++c)
  {
    const KinematicCone& cone = cones.cones[c];
    std::set<int> in_cone;
    for (const std::vector<int>& annulus : cone.cone.annuli)
      in_cone.insert (annulus.begin (), annulus.end ());
    // Joints of this limb: the tip's ancestors up to the branching joint it hangs from (that
    // one belongs to the trunk), those that bend, where the cone reaches them.
    for (int j = gt.joints[s.tip_joints[c]].parent;
         j >= 0 && gt.children (j).size () == 1 && gt.joints[j].parent >= 0;
         j = gt.joints[j].parent)
    {
      const Eigen::Vector3d joint = *gt.positions[ref][j];
      if (!gt.articulated[j])
        continue;
      if (!in_cone.count (nearestVertex (mesh, joint)))
      {
        ++out.outside;
        continue;
      }
      ++out.joints;
      bool found = false;
      double nearest = std::numeric_limits<double>::infinity ();
      for (const ConeArea& area : cone.areas)
      {
        if (area.kind != AreaKind::NonRigid)
          continue;
        const double d = (centroid (mesh, area.vertices) - joint).norm () / diagonal;
        nearest = std::min (nearest, d);
        found = found
                || std::binary_search (area.vertices.begin (), area.vertices.end (),
                                       nearestVertex (mesh, joint))
                || d <= 0.02;
      }
      out.joints_found += found;
      out.worst_joint = std::max (out.worst_joint, nearest);
      if (!found)
        misses << " joint " << gt.joints[j].name << " (nearest non-rigid " << nearest * 100 << "%)";
    }
    for (const ConeArea& area : cone.areas)
    {
      if (area.kind != AreaKind::NonRigid)
        continue;
      ++out.non_rigid;
      const Eigen::Vector3d p = centroid (mesh, area.vertices);
      double nearest = std::numeric_limits<double>::infinity ();
      for (int j = 0; j < gt.jointCount (); ++j)
        if (!(gt.joints[j].parent >= 0 && gt.children (j).empty ()))  // tips are no joints
          nearest = std::min (nearest, (*gt.positions[ref][j] - p).norm () / diagonal);
      out.non_rigid_near += nearest <= 0.03;
      out.worst_non_rigid = std::max (out.worst_non_rigid, nearest);
      if (nearest > 0.03)
        misses << " non-rigid area of cone " << c << " annuli " << area.first_annulus << "-"
               << area.last_annulus << " at " << nearest * 100 << "% from a joint";
    }
  }
  out.misses = misses.str ();
  return out;
}

std::string
describe (const KinematicConeResult& result)
{
  std::ostringstream text;
  for (const KinematicCone& cone : result.intervals.at (0).cones)
  {
    text << "  cone " << cone.leaf << " (" << cone.cone.annulusCount () << " annuli):";
    for (const ConeArea& area : cone.areas)
      text << " " << (area.kind == AreaKind::Rigid ? "R" : "N") << area.first_annulus << "-"
           << area.last_annulus;
    text << "\n    merge:";
    for (double m : cone.merge_errors)
      text << " " << (std::isnan (m) ? std::string ("-") : std::to_string (m).substr (0, 4));
    text << "\n";
  }
  return text.str ();
}

struct BodyCase
{
  const char* preset;
  std::uint64_t seed;
  double noise;
};

/** Human, quadruped and octopus, each clean and with noise 0.005, on seeds first_seed,
  * first_seed + 1, ... (each suite its own fresh seeds). */
std::vector<BodyCase>
bodyCases (std::uint64_t first_seed)
{
  return {BodyCase{"human", first_seed, 0.0}, BodyCase{"human", first_seed + 1, 0.005},
                            BodyCase{"quadruped", first_seed + 2, 0.0}, BodyCase{"quadruped", first_seed + 3, 0.005},
                            BodyCase{"octopus", first_seed + 4, 0.0}, BodyCase{"octopus", first_seed + 5, 0.005}};
}

std::string
caseName (const ::testing::TestParamInfo<BodyCase>& info)
{
  return std::string (info.param.preset) + "_seed" + std::to_string (info.param.seed) +
         (info.param.noise > 0.0 ? "_noisy" : "_clean");
}

class KinematicConesOnBodies : public ::testing::TestWithParam<BodyCase>
{};

/** The measured figures of one body (printed, so that the report can quote them). */
struct Measured
{
  Score at_default;
  Score at_auto;
  double auto_theta_r = 0.0;
};

Measured
measure (const Scenario& s, const char* name)
{
  KinematicConeEstimator estimator;
  estimator.setInputInterval (s.interval);
  configure (estimator);
  KinematicConeResult fixed;
  estimator.estimate (fixed);
  estimator.setAutoMergeThreshold (true);
  KinematicConeResult automatic;
  estimator.estimate (automatic);
  Measured m{score (s, fixed), score (s, automatic), automatic.theta_r};
  std::cout << name << ": " << s.interval->frames[0].vertexCount ()
            << " vertices, theta_r auto = " << m.auto_theta_r << "\n  theta_r 1.2: joints "
            << m.at_default.joints_found << "/" << m.at_default.joints << " (worst "
            << 100.0 * m.at_default.worst_joint << "%), non-rigid near "
            << m.at_default.non_rigid_near << "/" << m.at_default.non_rigid << " (worst "
            << 100.0 * m.at_default.worst_non_rigid << "%)"
            << "\n  theta_r auto: joints " << m.at_auto.joints_found << "/" << m.at_auto.joints
            << ", non-rigid near " << m.at_auto.non_rigid_near << "/" << m.at_auto.non_rigid
            << "\n  misses at 1.2:" << m.at_default.misses << "\n"
            << describe (fixed);
  return m;
}

}  // namespace

// Issue 5's bars, measured on seeds not used for tuning (101-106), at theta_r = 1.2:
//   human 101 clean     joints 13/13, non-rigid near a joint 12/14
//   human 102 noisy     joints 12/13, non-rigid near 14/16
//   quadruped 103 clean joints 14/17, non-rigid near  8/10
//   quadruped 104 noisy joints 13/17, non-rigid near 15/17
//   octopus 105 clean   joints 24/24, non-rigid near 14/19
//   octopus 106 noisy   joints 18/24, non-rigid near 24/25
// The first bar (every bending limb joint in or within 2% of a non-rigid area) is reached on
// the clean human and octopus and is asserted there; elsewhere, and for the second bar (no
// non-rigid area farther than 3% from a joint), it is not: these tests assert a regression
// floor of 70% instead, named as such, and the report gives the figures and the causes.
TEST_P (KinematicConesOnBodies, MeasuredAgainstTheIssueBars)
{
  const BodyCase param = GetParam ();
  const Scenario s = makeScenario (param.preset, param.seed, param.noise);
  const Measured m = measure (s, caseName (::testing::TestParamInfo<BodyCase> (param, 0)).c_str ());
  const Score& d = m.at_default;
  ASSERT_GE (d.joints, 8) << "too few articulated joints inside cones: the test would check little";
  EXPECT_EQ (d.outside, 0) << "a bending limb joint lies beyond the end of its cone";
  const bool bar_reached
      = (std::string (param.preset) == "human" || std::string (param.preset) == "octopus")
        && param.noise == 0.0;
  if (bar_reached)
  {
    EXPECT_EQ (d.joints_found, d.joints) << "issue 5 bar 1:" << d.misses;
  }
  // Regression floor, not the issue's bar.
  EXPECT_GE (d.joints_found, 0.7 * d.joints) << d.misses;
  EXPECT_GE (d.non_rigid_near, 0.7 * d.non_rigid) << d.misses;
  // theta_r = auto stays in the paper's range (whether it does as well as 1.2: see the report).
  EXPECT_GE (m.auto_theta_r, 1.0);
  EXPECT_LE (m.auto_theta_r, 2.0);
}

INSTANTIATE_TEST_SUITE_P (Bodies, KinematicConesOnBodies, ::testing::ValuesIn (bodyCases (101)), caseName);

// Issue 5's bars as the pipeline meets them: frames re-triangulated independently, denoised
// and aligned by Step II as one 24-frame interval, with the settings kinematic_estimate uses
// (recommendedConeSettings (), theta_r = auto) and the same settings at theta_r = 1.2. Seeds
// 111-116 were not used for anything else. Measured (bending limb joints in or within 2% of a
// non-rigid area / inside cones; non-rigid areas within 3% of a joint / all):
//                         leaves  theta_r  auto: joints  near     1.2: joints  near
//   human 111 clean         5      1.55         7/13    10/20          11/13   0/9
//   human 112 noisy         5      1.65         8/13    10/19          12/13   5/11
//   quadruped 113 clean     6      1.7         11/17    14/16          15/17   5/9
//   quadruped 114 noisy     6      1.6         11/17    13/16          17/17   4/8
//   octopus 115 clean       9      1.75        24/24    24/32          23/24   9/17
//   octopus 116 noisy       9      1.3         22/24    24/31          22/24  14/20
// (Step II with its rigidity pass; before it, auto found 69/108 joints and 86/132 areas near
// one, against 83/108 and 95/134 now.)
// Neither bar holds. At 1.2 the merge-errors of Step II's output mostly exceed the threshold,
// so whole cones become few long non-rigid areas: every joint lies in one, and their centroids
// lie far from any joint. theta_r = auto cuts more, shorter areas: more of them near a joint,
// but some joints fall between them (end to end it gives recall 0.72 against 0.29 for 1.2,
// doc/kinematics.md). The test asserts the range of theta_r = auto and a regression floor
// below the figures.
class KinematicConesOnAlignedBodies : public ::testing::TestWithParam<BodyCase>
{};

TEST_P (KinematicConesOnAlignedBodies, MeasuredAgainstTheIssueBars)
{
  const BodyCase param = GetParam ();
  const Scenario s = makeAlignedScenario (param.preset, param.seed, param.noise);
  KinematicConeEstimator estimator = recommendedConeSettings ();
  estimator.setInputInterval (s.interval);
  KinematicConeResult automatic;
  estimator.estimate (automatic);
  estimator.setAutoMergeThreshold (false);
  estimator.setMergeThreshold (1.2);
  KinematicConeResult fixed;
  estimator.estimate (fixed);
  const Score a = score (s, automatic);
  const Score f = score (s, fixed);
  std::cout << "[ figures  ] " << caseName (::testing::TestParamInfo<BodyCase> (param, 0)) << " after Step II: "
            << s.interval->leaves.size () << " leaves, theta_r auto = " << automatic.theta_r << ": joints "
            << a.joints_found << "/" << a.joints << ", non-rigid near a joint " << a.non_rigid_near << "/"
            << a.non_rigid << "; theta_r 1.2: joints " << f.joints_found << "/" << f.joints << ", non-rigid near "
            << f.non_rigid_near << "/" << f.non_rigid << "\n  misses (auto):" << a.misses << "\n";
  ASSERT_GE (a.joints, 6) << "too few articulated joints inside cones: the test would check little";
  EXPECT_GE (automatic.theta_r, 1.0);
  EXPECT_LE (automatic.theta_r, 2.0);
  // Regression floor, not the issue's bars.
  EXPECT_GE (a.joints_found, 0.25 * a.joints) << a.misses;
  EXPECT_GE (a.non_rigid_near, 0.2 * a.non_rigid) << a.misses;
}

INSTANTIATE_TEST_SUITE_P (Bodies, KinematicConesOnAlignedBodies, ::testing::ValuesIn (bodyCases (111)), caseName);

TEST (KinematicConeEstimator, PaperDefaultsGiveConsistentConesLabelsAndOverlaps)
{
  const Scenario s = makeScenario ("human", 201, 0.0);
  KinematicConeEstimator estimator;  // the paper's settings: 1/25, consecutive frames, 1.2
  EXPECT_DOUBLE_EQ (estimator.getMergeThreshold (), 1.2);
  EXPECT_DOUBLE_EQ (estimator.getAnnulusWidthFraction (), 1.0 / 25.0);
  estimator.setInputInterval (s.interval);
  KinematicConeResult result;
  estimator.estimate (result);
  ASSERT_EQ (result.intervals.size (), 1u);
  const IntervalCones& cones = result.intervals[0];
  const TriangleMesh& mesh = s.interval->frames[s.interval->reference_frame];
  ASSERT_EQ (cones.cones.size (), s.interval->leaves.size ());
  ASSERT_EQ (static_cast<int> (cones.labels.size ()), mesh.vertexCount ());
  EXPECT_DOUBLE_EQ (result.theta_r, 1.2);
  EXPECT_FALSE (result.automatic_theta_r);

  std::vector<int> cones_of_vertex (static_cast<std::size_t> (mesh.vertexCount ()), 0);
  std::set<int> labels_seen;
  for (const KinematicCone& cone : cones.cones)
  {
    // A^0 holds the leaf; every limb cone of a human ends where the body branches.
    ASSERT_GT (cone.cone.annulusCount (), 2);
    EXPECT_TRUE (std::binary_search (cone.cone.annuli[0].begin (), cone.cone.annuli[0].end (),
                                     cone.leaf_vertex));
    EXPECT_TRUE (cone.cone.ends_at_branch);
    // Areas tile the annuli in order from the leaf, the leaf's area is rigid, kinds alternate
    // (contiguous non-rigid clusters form one area).
    ASSERT_FALSE (cone.areas.empty ());
    EXPECT_EQ (cone.areas.front ().first_annulus, 0);
    EXPECT_EQ (cone.areas.front ().kind, AreaKind::Rigid);
    EXPECT_EQ (cone.areas.back ().last_annulus, cone.cone.annulusCount () - 1);
    for (std::size_t a = 0; a < cone.areas.size (); ++a)
    {
      const ConeArea& area = cone.areas[a];
      EXPECT_TRUE (labels_seen.insert (area.label).second) << "labels are unique in the interval";
      if (a > 0)
      {
        EXPECT_EQ (area.first_annulus, cone.areas[a - 1].last_annulus + 1);
        if (area.kind == AreaKind::NonRigid)
        {
          EXPECT_EQ (cone.areas[a - 1].kind, AreaKind::Rigid);
        }
      }
      if (area.kind == AreaKind::Rigid && a > 0)
      {
        EXPECT_GE (area.last_annulus - area.first_annulus, 1)
            << "a rigid area is a cluster of two or more annuli";
      }
    }
    std::set<int> in_cone;
    for (const std::vector<int>& annulus : cone.cone.annuli)
      in_cone.insert (annulus.begin (), annulus.end ());
    for (int v : in_cone)
      ++cones_of_vertex[v];
  }
  // Cones overlap where the limbs meet (Fig. 7), and the overlaps are kept.
  int overlapping = 0, undefined = 0;
  for (int v = 0; v < mesh.vertexCount (); ++v)
  {
    overlapping += cones_of_vertex[v] > 1;
    undefined += cones_of_vertex[v] == 0;
    EXPECT_EQ (cones.labels[v] < 0, cones_of_vertex[v] == 0) << v;
    if (cones.labels[v] >= 0)
    {
      EXPECT_TRUE (labels_seen.count (cones.labels[v]));
    }
  }
  EXPECT_GT (overlapping, 0);
  EXPECT_GT (undefined, 0)
      << "the trunk below the branching is in no cone (Step III.ii's undefined area)";
}

TEST (KinematicConeEstimator, AutomaticThresholdMaximisesClusteredSubSurfaces)
{
  const Scenario s = makeScenario ("quadruped", 202, 0.0);
  KinematicConeEstimator estimator;
  estimator.setInputInterval (s.interval);
  configure (estimator);
  estimator.setAutoMergeThreshold (true);
  KinematicConeResult result;
  estimator.estimate (result);
  ASSERT_EQ (result.sweep.size (), 21u);  // 1.0 .. 2.0 by 0.05
  EXPECT_TRUE (result.automatic_theta_r);
  int best = 0;
  for (const ThresholdScore& point : result.sweep)
    best = std::max (best, point.clustered_sub_surfaces);
  int chosen = -1, counted = 0;
  for (const ThresholdScore& point : result.sweep)
    if (std::abs (point.theta_r - result.theta_r) < 1e-9)
      chosen = point.clustered_sub_surfaces;
  for (const KinematicCone& cone : result.intervals[0].cones)
    counted += cone.clusteredSubSurfaces ();
  EXPECT_EQ (chosen, best);
  EXPECT_EQ (counted, best) << "the result is the clustering at the chosen threshold";
  EXPECT_GT (best, 0);
}

TEST (KinematicConeEstimator, RejectsBadInput)
{
  KinematicConeEstimator estimator;
  KinematicConeResult result;
  EXPECT_THROW (estimator.estimate (result), KinematicsException);  // no input
  Scenario s = makeScenario ("human", 203, 0.0);
  auto broken = std::make_shared<AlignedInterval> (*s.interval);
  broken->reference_frame = kFrames + 3;
  estimator.setInputInterval (broken);
  EXPECT_THROW (estimator.estimate (result), KinematicsException);
  broken = std::make_shared<AlignedInterval> (*s.interval);
  broken->leaves[0].reference_vertex = broken->frames[0].vertexCount ();
  estimator.setInputInterval (broken);
  EXPECT_THROW (estimator.estimate (result), KinematicsException);
  estimator.setInputInterval (s.interval);
  estimator.setNoiseFloor (0.0);
  EXPECT_THROW (estimator.estimate (result), KinematicsException);
  estimator.setNoiseFloor (1e-4);
  estimator.setFrameStep (0);
  EXPECT_THROW (estimator.estimate (result), KinematicsException);
  EXPECT_THROW (estimator.setMergeThresholdSweep (2.0, 1.0, 0.1), KinematicsException);
}

namespace {

/** Two contiguous intervals cut from one fixed-connectivity sequence (so vertex v is the same
  * surface point in both), frames 0-11 and 12-23.
  */
std::vector<AlignedInterval::ConstPtr>
twoIntervals (const Scenario& s, std::vector<Leaf> second_leaves)
{
  std::vector<AlignedInterval::ConstPtr> out;
  for (int half = 0; half < 2; ++half)
  {
    auto interval = std::make_shared<AlignedInterval> ();
    interval->interval = Interval{half * kFrames / 2, (half + 1) * kFrames / 2 - 1};
    interval->reference_frame = interval->interval.begin + kFrames / 4;
    std::vector<TriangleMesh> frames;
    for (int f = interval->interval.begin; f <= interval->interval.end; ++f)
      frames.push_back (s.interval->frames[f]);
    interval->frames = MeshSequence (frames);
    interval->leaves = half == 0 ? s.interval->leaves : second_leaves;
    for (Leaf& leaf : interval->leaves)
      leaf.track.assign (static_cast<std::size_t> (kFrames / 2), leaf.reference_vertex);
    out.push_back (interval);
  }
  return out;
}

const KinematicCone*
coneOfTrack (const IntervalCones& cones, int track)
{
  for (const KinematicCone& cone : cones.cones)
    if (cone.track == track)
      return &cone;
  return nullptr;
}

}  // namespace

TEST (KinematicConeEstimator, ALostConeIsMappedIntoTheIntervalAndSharesItsLabels)
{
  const Scenario s = makeScenario ("human", 204, 0.0);
  // The second interval misses leaf 1 (as when a hand touches the body and its tip is gone).
  std::vector<Leaf> second = s.interval->leaves;
  second.erase (second.begin () + 1);
  KinematicConeEstimator estimator;
  configure (estimator);
  estimator.setInputIntervals (twoIntervals (s, second));
  KinematicConeResult result;
  estimator.estimate (result);
  ASSERT_EQ (result.intervals.size (), 2u);
  const IntervalCones& first = result.intervals[0];
  const IntervalCones& later = result.intervals[1];
  ASSERT_EQ (first.cones.size (), s.interval->leaves.size ());
  ASSERT_EQ (later.cones.size (), s.interval->leaves.size ()) << "the lost cone is mapped in";
  const KinematicCone& lost = first.cones[1];
  const KinematicCone* mapped = coneOfTrack (later, lost.track);
  ASSERT_NE (mapped, nullptr);
  EXPECT_TRUE (mapped->mapped);
  EXPECT_EQ (mapped->leaf, -1);
  // Same connectivity in both intervals: the mapped annuli are nearly the same vertices (the
  // nearest vertex one frame later is sometimes a neighbour, so an annulus may shift by one).
  ASSERT_GE (mapped->cone.annulusCount (), lost.cone.annulusCount () - 1);
  std::vector<int> annulus_of (static_cast<std::size_t> (s.interval->frames[0].vertexCount ()),
                               -100);
  int original = 0, mapped_count = 0, close = 0;
  for (int k = 0; k < lost.cone.annulusCount (); ++k)
    for (int v : lost.cone.annuli[k])
    {
      annulus_of[v] = k;
      ++original;
    }
  for (int k = 0; k < mapped->cone.annulusCount (); ++k)
    for (int v : mapped->cone.annuli[k])
    {
      ++mapped_count;
      close += std::abs (annulus_of[v] - k) <= 1;
    }
  EXPECT_GT (close, 0.95 * mapped_count);
  EXPECT_NEAR (mapped_count, original, 0.1 * original);
  // Every matched or mapped pair of cones has the same kinds annulus by annulus (label transfer).
  for (const KinematicCone& cone : first.cones)
  {
    const KinematicCone* other = coneOfTrack (later, cone.track);
    ASSERT_NE (other, nullptr) << "track " << cone.track;
    auto kindAt = [] (const KinematicCone& c, int k) {
      for (const ConeArea& area : c.areas)
        if (k >= area.first_annulus && k <= area.last_annulus)
          return area.kind;
      return AreaKind::Rigid;
    };
    const int shared = std::min (cone.cone.annulusCount (), other->cone.annulusCount ());
    for (int k = 0; k < shared; ++k)
      EXPECT_EQ (kindAt (cone, k), kindAt (*other, k))
          << "track " << cone.track << " annulus " << k;
  }
}

TEST (KinematicConeEstimator, AnErroneousConeIsRejectedAndReplacedByTheMappedOne)
{
  const Scenario s = makeScenario ("human", 205, 0.0);
  const Skeleton& gt = s.sequence.ground_truth;
  // In the second interval leaf 1 sits on the middle of its limb instead of the tip (farther
  // than eq. 7's theta from where the tip was): its cone is a stub of one or two annuli.
  const int tip = s.tip_joints[1];
  const int mid = gt.joints[gt.joints[tip].parent].parent;  // two joints up from the tip
  const int reference = kFrames / 2 + kFrames / 4;
  std::vector<Leaf> second = s.interval->leaves;
  second[1].reference_vertex
      = nearestVertex (s.interval->frames[reference], *gt.positions[reference][mid]);
  KinematicConeEstimator estimator;
  configure (estimator);
  estimator.setInputIntervals (twoIntervals (s, second));
  KinematicConeResult result;
  estimator.estimate (result);
  const IntervalCones& first = result.intervals[0];
  const IntervalCones& later = result.intervals[1];
  EXPECT_TRUE (first.rejected_leaves.empty ());
  ASSERT_EQ (later.rejected_leaves, std::vector<int> ({1}));
  const KinematicCone* mapped = coneOfTrack (later, first.cones[1].track);
  ASSERT_NE (mapped, nullptr);
  EXPECT_TRUE (mapped->mapped);
  EXPECT_EQ (later.cones.size (), first.cones.size ());
}

TEST (KinematicConeEstimator, AConeCutShortIsRejectedAndReplacedByTheMappedOne)
{
  const Scenario s = makeScenario ("human", 206, 0.0);
  const Skeleton& gt = s.sequence.ground_truth;
  // In the second interval leaf 1 sits on the middle of its limb (two joints up from the tip):
  // its rings split at once, half going to the tip and half up the limb, as a hand's rings
  // close through the head it touches. Eq. (7)'s theta is set to the whole diagonal, so that
  // the two leaves are paired, as a hand on the head stays where it was.
  const int leaf = 1;
  const int tip = s.tip_joints[leaf];
  const int mid = gt.joints[gt.joints[tip].parent].parent;
  const int reference = kFrames / 2 + kFrames / 4;
  std::vector<Leaf> second = s.interval->leaves;
  second[leaf].reference_vertex = nearestVertex (s.interval->frames[reference], *gt.positions[reference][mid]);
  const auto conesWith = [&] (double ratio) {
    KinematicConeEstimator estimator;
    configure (estimator);
    estimator.setMinimumAnnulusRatio (ratio);
    estimator.setLeafMatchDistance (1.0);
    estimator.setInputIntervals (twoIntervals (s, second));
    KinematicConeResult result;
    estimator.estimate (result);
    return result;
  };
  // As the paper: matched, so the stub stays.
  const KinematicConeResult paper = conesWith (0.0);
  const int track = paper.intervals[0].cones[leaf].track;
  const KinematicCone* stub = coneOfTrack (paper.intervals[1], track);
  ASSERT_NE (stub, nullptr);
  EXPECT_FALSE (stub->mapped) << "eq. (7) pairs the leaves";
  const double ratio = KinematicConeEstimator ().getMinimumAnnulusRatio ();
  ASSERT_LT (stub->cone.annulusCount (), ratio * paper.intervals[0].cones[leaf].cone.annulusCount ());

  // By default the stub is rejected and the whole cone mapped in its place.
  const KinematicConeResult result = conesWith (ratio);
  const IntervalCones& first = result.intervals[0];
  const IntervalCones& later = result.intervals[1];
  EXPECT_TRUE (paper.intervals[1].rejected_leaves.empty ());
  EXPECT_TRUE (first.rejected_leaves.empty ());
  EXPECT_EQ (later.rejected_leaves, std::vector<int> ({leaf}));
  const KinematicCone* mapped = coneOfTrack (later, track);
  ASSERT_NE (mapped, nullptr);
  EXPECT_TRUE (mapped->mapped);
  EXPECT_GE (mapped->cone.annulusCount (), first.cones[leaf].cone.annulusCount () - 1);
  EXPECT_EQ (later.cones.size (), first.cones.size ());

  EXPECT_THROW (conesWith (-0.1), KinematicsException);
  EXPECT_THROW (conesWith (1.5), KinematicsException);
}

TEST (AnnulusClustering, SharedFlagsAreTheVoteOfAtLeastHalfTheConesThatHaveTheAnnulus)
{
  // One or two cones: the union.
  EXPECT_EQ (sharedNonRigidFlags ({{false, true, false}}), (std::vector<bool>{false, true, false}));
  EXPECT_EQ (sharedNonRigidFlags ({{false, true, false, false}, {false, false, true, false}}),
             (std::vector<bool>{false, true, true, false}));
  // Three cones: a cut that one interval alone makes is noise; two of three is a joint.
  EXPECT_EQ (sharedNonRigidFlags ({{false, true, false, true, false},
                                   {false, true, false, false, false},
                                   {false, false, true, false, true}}),
             (std::vector<bool>{false, true, false, false, false}));
  // A shorter cone (a limb cut short by contact) does not vote on the annuli it lacks.
  EXPECT_EQ (sharedNonRigidFlags ({{false, true}, {false, true, false, true}, {false, false, false, true}}),
             (std::vector<bool>{false, true, false, true}));
  EXPECT_TRUE (sharedNonRigidFlags ({}).empty ());
}
