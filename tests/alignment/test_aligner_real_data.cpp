// Step II on the real captures of ../shared/data (skipped where they are absent): the crane
// (fixed connectivity: passed through, and re-triangulated: correspondence error against the
// capture's own vertex correspondence) and the time-varying TVMC humans (distance from the
// deformed reference to every frame).
#include "align_as_one.h"
#include "retriangulate.h"
#include "test_data.h"

#include <pcl/kinematics/alignment/geodesic_aligner.h>
#include <pcl/kinematics/alignment/surface_projection.h>
#include <pcl/kinematics/io/sequence_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace pcl::kinematics;

namespace {

/** The first \a count frames of the sequence in \a folder. */
MeshSequence::Ptr
firstFrames (const std::filesystem::path& folder, int count)
{
  const MeshSequence all = io::loadMeshSequence (folder.string ());
  auto frames = std::make_shared<MeshSequence> ();
  for (int f = 0; f < std::min (count, all.size ()); ++f)
    frames->addFrame (all[f], all.source (f));
  return frames;
}

}  // namespace

TEST (GeodesicAlignerRealData, CraneIsPassedThroughWithItsFiveTips)
{
  PCL_KINEMATICS_REQUIRE_DATA ("crane");
  const MeshSequence::Ptr crane = firstFrames (data_dir, 10);
  ASSERT_TRUE (crane->sharesConnectivity ());
  const std::vector<AlignedInterval> aligned = test::alignAsOneInterval (crane);
  ASSERT_EQ (aligned.size (), 1u);
  EXPECT_FALSE (aligned[0].deformed);
  EXPECT_EQ (aligned[0].residuals, std::vector<double> (10, 0.0));
  EXPECT_EQ (aligned[0].leaves.size (), 5u);  // head, hands, feet
  for (int f = 0; f < 10; ++f)
    EXPECT_EQ (aligned[0].frames[f].vertices (), (*crane)[f].vertices ());
}

TEST (GeodesicAlignerRealData, RetriangulatedCraneCorrespondence)
{
  PCL_KINEMATICS_REQUIRE_DATA ("crane");
  const MeshSequence::Ptr crane = firstFrames (data_dir, 9);
  std::mt19937 rng (17);
  std::vector<test::Retriangulated> frames;
  auto input = std::make_shared<MeshSequence> ();
  for (int f = 0; f < crane->size (); ++f)
  {
    frames.push_back (test::retriangulate ((*crane)[f], rng));
    input->addFrame (frames.back ().mesh);
  }
  const std::vector<AlignedInterval> aligned = test::alignAsOneInterval (input);
  ASSERT_EQ (aligned.size (), 1u);
  const AlignedInterval& result = aligned[0];
  EXPECT_TRUE (result.deformed);
  EXPECT_EQ (result.leaves.size (), 5u);
  const double diagonal = (*crane)[0].boundingBoxDiagonal ();
  const test::Retriangulated& reference = frames[result.reference_frame];
  std::vector<double> errors;
  for (int f = 0; f < crane->size (); ++f)
    for (int v = 0; v < reference.mesh.vertexCount (); ++v)
      errors.push_back ((result.frames[f].vertex (v) - test::truePosition (reference, v, (*crane)[f])).norm () / diagonal);
  double mean = 0.0;
  for (const double e : errors)
    mean += e / static_cast<double> (errors.size ());
  std::nth_element (errors.begin (), errors.begin () + static_cast<std::ptrdiff_t> (errors.size () / 2), errors.end ());
  const double median = errors[errors.size () / 2];
  std::printf ("[ figures  ] crane re-triangulated, %d frames: correspondence error mean %.3f%% median %.3f%% of the "
               "diagonal\n",
               crane->size (), 100.0 * mean, 100.0 * median);
  EXPECT_LE (mean, 0.01);
  EXPECT_LE (median, 0.005);
}

class TvmcAlignment : public ::testing::TestWithParam<std::string>
{};

TEST_P (TvmcAlignment, DeformedReferenceLiesOnEveryFrame)
{
  PCL_KINEMATICS_REQUIRE_DATA ("tvmc/" + GetParam ());
  auto input = std::make_shared<MeshSequence> (io::loadMeshSequence (data_dir.string ()));
  ASSERT_FALSE (input->sharesConnectivity ());
  const std::vector<AlignedInterval> aligned = test::alignAsOneInterval (input);
  ASSERT_EQ (aligned.size (), 1u);
  const AlignedInterval& result = aligned[0];
  EXPECT_TRUE (result.frames.sharesConnectivity ());
  EXPECT_GE (result.leaves.size (), 4u);
  const double diagonal = (*input)[0].boundingBoxDiagonal ();
  double mean = 0.0, worst = 0.0;
  for (int f = 0; f < input->size (); ++f)
  {
    SurfaceProjection projection;
    projection.setInputMesh ((*input)[f]);
    const double d = projection.meanDistance (result.frames[f].vertices ()) / diagonal;
    mean += d / input->size ();
    worst = std::max (worst, d);
  }
  std::printf ("[ figures  ] tvmc %s: %zu leaves, distance to target mean %.4f%% worst frame %.4f%% of the diagonal\n",
               GetParam ().c_str (), result.leaves.size (), 100.0 * mean, 100.0 * worst);
  EXPECT_LE (mean, 0.005);
}

INSTANTIATE_TEST_SUITE_P (Captures, TvmcAlignment, ::testing::Values ("mitch", "thomas"));
