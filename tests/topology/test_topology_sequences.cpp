// Step I on generated bodies (ground truth known) and, when present, on the real captures.
#include "test_data.h"

#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/topology/topology_segmenter.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <tuple>

using namespace pcl::kinematics;

namespace {

synthetic::SyntheticSequence
generate (const std::string& preset, int seed, bool contact, double noise, int frames = 40)
{
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset (preset);
  generator.setFrameCount (frames);
  generator.setSeed (seed);
  generator.setContact (contact);
  generator.setNoise (noise);
  synthetic::SyntheticSequence sequence;
  generator.generate (sequence);
  return sequence;
}

std::vector<int>
cutFrames (const MeshSequence& frames)
{
  TopologySegmenter segmenter;
  segmenter.setInputSequence (std::make_shared<MeshSequence> (frames));
  std::vector<Interval> intervals;
  segmenter.segment (intervals);
  EXPECT_TRUE (coversSequence (intervals, frames.size ()));
  return segmenter.getCutFrames ();
}

bool
within (int frame, const std::vector<int>& frames, int tolerance)
{
  for (int f : frames)
    if (std::abs (f - frame) <= tolerance)
      return true;
  return false;
}

class ContactSequence : public ::testing::TestWithParam<std::tuple<int, double>>
{};

}  // namespace

TEST_P (ContactSequence, EveryTopologyChangeStartsAnIntervalAndNothingElseDoes)
{
  const auto [seed, noise] = GetParam ();
  const synthetic::SyntheticSequence sequence = generate ("human", seed, true, noise);
  const std::vector<int>& changes = sequence.ground_truth.topology_changes;
  ASSERT_FALSE (changes.empty ()) << "the generator made no contact";
  const std::vector<int> cuts = cutFrames (sequence.frames);
  for (int change : changes)
    EXPECT_TRUE (within (change, cuts, 2)) << "no interval starts near the change at frame " << change;
  for (int cut : cuts)
    EXPECT_TRUE (within (cut, changes, 2)) << "interval start at frame " << cut << " is no topology change";
}

INSTANTIATE_TEST_SUITE_P (HumanWithContact, ContactSequence,
                          ::testing::Combine (::testing::Values (101, 202, 303), ::testing::Values (0.0, 0.005)));

TEST (TopologySegmenterSequences, OneIntervalWithoutContact)
{
  for (const auto& [preset, seed, noise] :
       {std::tuple<std::string, int, double>{"human", 404, 0.0}, {"human", 505, 0.005},
        {"quadruped", 606, 0.0}, {"octopus", 707, 0.005}, {"snake", 808, 0.0}})
  {
    const synthetic::SyntheticSequence sequence = generate (preset, seed, false, noise);
    EXPECT_TRUE (cutFrames (sequence.frames).empty ()) << preset << " seed " << seed << " noise " << noise;
  }
}

TEST (TopologySegmenterSequences, TheCraneCaptureIsOneInterval)
{
  PCL_KINEMATICS_REQUIRE_DATA ("crane");
  const MeshSequence crane = io::loadMeshSequence (data_dir.string ());
  EXPECT_TRUE (cutFrames (crane).empty ());
}

TEST (TopologySegmenterSequences, TheTimeVaryingCapturesCutWhereTheirGenusChanges)
{
  PCL_KINEMATICS_REQUIRE_DATA ("tvmc");
  // mitch keeps one closed genus-0 surface (once its texture seams are welded).
  EXPECT_TRUE (cutFrames (io::loadMeshSequence ((data_dir / "mitch").string ())).empty ());
  // thomas' reconstruction gains a second handle in frames 1-3 and 7-9 (genus 1 -> 2 -> 1),
  // which the mu histograms barely see: the signature rule cuts there, the mu rule alone not.
  // Frame 0 alone before the first change would be an interval of one frame: a glitch, so the
  // first interval is 0-3.
  const MeshSequence thomas = io::loadMeshSequence ((data_dir / "thomas").string ());
  EXPECT_EQ (cutFrames (thomas), (std::vector<int>{4, 7}));
  TopologySegmenter every_change;
  every_change.setMaximumGlitchFrames (0);
  every_change.setInputSequence (std::make_shared<MeshSequence> (thomas));
  std::vector<Interval> cut_everywhere;
  every_change.segment (cut_everywhere);
  EXPECT_EQ (every_change.getCutFrames (), (std::vector<int>{1, 4, 7}));
  TopologySegmenter mu_only;
  mu_only.setUseTopologySignature (false);
  mu_only.setInputSequence (std::make_shared<MeshSequence> (thomas));
  std::vector<Interval> intervals;
  mu_only.segment (intervals);
  EXPECT_EQ (intervals.size (), 1u);
  ASSERT_EQ (mu_only.getSignatures ().size (), 10u);
  EXPECT_EQ (mu_only.getSignatures ()[0].genus, 1);
  EXPECT_EQ (mu_only.getSignatures ()[1].genus, 2);
}
