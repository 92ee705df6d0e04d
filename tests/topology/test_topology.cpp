#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/synthetic/primitives.h>
#include <pcl/kinematics/topology/histogram_correlation.h>
#include <pcl/kinematics/topology/topology_segmenter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace pcl::kinematics;

namespace {

/** An ellipsoid whose long axis breathes over time, with a little vertex noise. */
TriangleMesh
breathingEllipsoid (int frame, std::mt19937& rng, int subdivisions)
{
  // Connectivity varies from frame to frame, as in 3D video.
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, subdivisions + frame % 2);
  std::normal_distribution<double> noise (0.0, 0.003);
  Vertices v = sphere.vertices ();
  const double stretch = 2.0 + 0.3 * std::sin (0.4 * frame);
  for (int i = 0; i < v.rows (); ++i)
    v.row (i) = Eigen::RowVector3d (stretch * v (i, 0) + noise (rng), v (i, 1) + noise (rng), v (i, 2) + noise (rng));
  return sphere.withVertices (v);
}

TriangleMesh
wobblingTorus (int frame)
{
  return synthetic::makeTorus (2.0 + 0.05 * std::sin (0.5 * frame), 0.8, 48 + frame % 3, 20);
}

MeshSequence::ConstPtr
sequenceWithTorusSpan (int frames, int torus_begin, int torus_end, int subdivisions = 3)
{
  std::mt19937 rng (7);
  auto sequence = std::make_shared<MeshSequence> ();
  for (int f = 0; f < frames; ++f)
    sequence->addFrame (f >= torus_begin && f < torus_end ? wobblingTorus (f) : breathingEllipsoid (f, rng, subdivisions));
  return sequence;
}

}  // namespace

TEST (HistogramCorrelation, IsPearsonCorrelation)
{
  Eigen::VectorXd a (4), b (4);
  a << 0.1, 0.2, 0.3, 0.4;
  b << 0.4, 0.3, 0.2, 0.1;
  EXPECT_NEAR (histogramCorrelation (a, a), 1.0, 1e-12);
  EXPECT_NEAR (histogramCorrelation (a, b), -1.0, 1e-12);
  EXPECT_NEAR (histogramCorrelation (a, 2.0 * a), 1.0, 1e-12);
  EXPECT_EQ (histogramCorrelation (Eigen::VectorXd::Constant (4, 0.25), Eigen::VectorXd::Constant (4, 0.25)), 1.0);
  EXPECT_THROW (histogramCorrelation (a, Eigen::VectorXd (3)), KinematicsException);
}

TEST (TopologySegmenter, OneIntervalWithoutTopologyChange)
{
  TopologySegmenter segmenter;
  segmenter.setInputSequence (sequenceWithTorusSpan (30, -1, -1));
  int reports = 0;
  segmenter.setProgressCallback ([&] (const Progress& p) {
    EXPECT_EQ (p.stage, "topology");
    EXPECT_EQ (p.total, 30u);
    ++reports;
  });
  std::vector<Interval> intervals;
  segmenter.segment (intervals);
  ASSERT_EQ (intervals.size (), 1u);
  EXPECT_EQ (intervals[0], (Interval{0, 29}));
  EXPECT_EQ (reports, 30);
  EXPECT_EQ (segmenter.getCorrelations ().size (), 29u);
  EXPECT_EQ (segmenter.getHistograms ().size (), 30u);
  for (double c : segmenter.getCorrelations ())
    EXPECT_GT (c, 0.8);
}

TEST (TopologySegmenter, CutsWhereTheGenusChangesAndChangesBack)
{
  for (MuMethod method : {MuMethod::Sampled, MuMethod::Exact})
  {
    TopologySegmenter segmenter;
    // Exact mu is quadratic: a coarser surface keeps the test quick.
    segmenter.setInputSequence (sequenceWithTorusSpan (36, 14, 23, method == MuMethod::Exact ? 2 : 3));
    MuFunction mu_function;
    mu_function.setMethod (method);
    segmenter.setMuFunction (mu_function);
    std::vector<Interval> intervals;
    segmenter.segment (intervals);
    ASSERT_EQ (intervals.size (), 3u) << "method " << static_cast<int> (method);
    EXPECT_EQ (intervals[0], (Interval{0, 13}));
    EXPECT_EQ (intervals[1], (Interval{14, 22}));
    EXPECT_EQ (intervals[2], (Interval{23, 35}));
    EXPECT_EQ (segmenter.getCutFrames (), (std::vector<int>{14, 23}));
  }
}

TEST (TopologySegmenter, AOneFrameTopologyBetweenTwoOfTheSameIsAGlitchNotACut)
{
  TopologySegmenter segmenter;
  segmenter.setInputSequence (sequenceWithTorusSpan (30, 12, 13));
  std::vector<Interval> intervals;
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 29}}));  // neither rule cuts: mu jumps there too
  EXPECT_EQ (segmenter.getGlitchFrames (), (std::vector<int>{12}));

  segmenter.setMaximumGlitchFrames (0);  // the paper's definition: every change cuts
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 11}, {12, 12}, {13, 29}}));
  EXPECT_TRUE (segmenter.getGlitchFrames ().empty ());
}

TEST (TopologySegmenter, GlitchesAreAsLongAsAllowedAndMayEndTheSequence)
{
  TopologySegmenter segmenter;
  std::vector<Interval> intervals;
  segmenter.setInputSequence (sequenceWithTorusSpan (30, 12, 14));
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 11}, {12, 13}, {14, 29}}));  // two frames: a change
  segmenter.setMaximumGlitchFrames (2);
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 29}}));
  EXPECT_EQ (segmenter.getGlitchFrames (), (std::vector<int>{12, 13}));

  segmenter.setMaximumGlitchFrames (1);
  for (const auto& [span, glitch] : {std::pair{Interval{0, 1}, 0}, std::pair{Interval{29, 30}, 29}})
  {
    segmenter.setInputSequence (sequenceWithTorusSpan (30, span.begin, span.end));
    segmenter.segment (intervals);
    EXPECT_EQ (intervals, (std::vector<Interval>{{0, 29}})) << "glitch at " << glitch;
    EXPECT_EQ (segmenter.getGlitchFrames (), (std::vector<int>{glitch}));
  }
}

TEST (TopologySegmenter, ShortRunsInARowBetweenTwoOfTheSameTopologyAreGlitchesToo)
{
  // A torus in frames 12 and 14 of an ellipsoid: every run from 12 to 14 is one frame long.
  std::mt19937 rng (5);
  auto sequence = std::make_shared<MeshSequence> ();
  for (int f = 0; f < 30; ++f)
    sequence->addFrame (f == 12 || f == 14 ? wobblingTorus (f) : breathingEllipsoid (f, rng, 3));
  TopologySegmenter segmenter;
  segmenter.setInputSequence (sequence);
  std::vector<Interval> intervals;
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 29}}));
  EXPECT_EQ (segmenter.getGlitchFrames (), (std::vector<int>{12, 14}));
}

TEST (TopologySegmenter, AOneFrameTopologyBetweenTwoOthersCutsOnceNotTwice)
{
  // An ellipsoid, one frame of a torus, then two ellipsoids apart: three topologies, but the
  // torus frame alone would be an interval without motion, so it goes with the later
  // interval (the earliest of the two equally good cuts) as a glitch.
  std::mt19937 rng (3);
  auto sequence = std::make_shared<MeshSequence> ();
  for (int f = 0; f < 30; ++f)
  {
    if (f == 12)
    {
      sequence->addFrame (wobblingTorus (f));
      continue;
    }
    const TriangleMesh one = breathingEllipsoid (f, rng, 3);
    if (f < 12)
    {
      sequence->addFrame (one);
      continue;
    }
    Vertices vertices (2 * one.vertexCount (), 3);
    vertices << one.vertices (), one.vertices ().rowwise () + Eigen::RowVector3d (6.0, 0.0, 0.0);
    Faces faces (2 * one.faceCount (), 3);
    faces << one.faces (), one.faces ().array () + one.vertexCount ();
    sequence->addFrame (TriangleMesh (std::move (vertices), std::move (faces)));
  }
  TopologySegmenter segmenter;
  segmenter.setInputSequence (sequence);
  std::vector<Interval> intervals;
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 11}, {12, 29}}));
  EXPECT_EQ (segmenter.getGlitchFrames (), (std::vector<int>{12}));

  segmenter.setMaximumGlitchFrames (0);
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 11}, {12, 12}, {13, 29}}));
}

TEST (TopologySegmenter, AChangeThatFlickersCutsOnce)
{
  // As CutsWhereTheGenusChangesAndChangesBack, a torus in frames 14-22 of an ellipsoid, but
  // the genus first flips for one frame (a torus in 12, an ellipsoid in 13) before it settles.
  // One cut there, at the first torus; the ellipsoid frame 13 is the glitch.
  std::mt19937 rng (7);
  auto sequence = std::make_shared<MeshSequence> ();
  for (int f = 0; f < 36; ++f)
    sequence->addFrame (f == 12 || (f >= 14 && f < 23) ? wobblingTorus (f) : breathingEllipsoid (f, rng, 3));
  TopologySegmenter segmenter;
  segmenter.setInputSequence (sequence);
  std::vector<Interval> intervals;
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 11}, {12, 22}, {23, 35}}));
  EXPECT_EQ (segmenter.getGlitchFrames (), (std::vector<int>{13}));

  // With glitches of up to 2 frames, the same single cut.
  segmenter.setMaximumGlitchFrames (2);
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 11}, {12, 22}, {23, 35}}));

  segmenter.setMaximumGlitchFrames (0);  // the paper's definition: every change cuts
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 11}, {12, 12}, {13, 13}, {14, 22}, {23, 35}}));
}

TEST (TopologySegmenter, ATopologyThatChangesEveryFrameIsReadAsTheMostFrequentOne)
{
  // No topology lasts two frames: a torus in every third frame of an ellipsoid, and in the
  // other sequence an ellipsoid in every third frame of a torus.
  for (const bool torus_mostly : {false, true})
  {
    std::mt19937 rng (13);
    auto sequence = std::make_shared<MeshSequence> ();
    std::vector<int> minority;
    for (int f = 0; f < 12; ++f)
    {
      const bool odd_one = f % 3 == 1;
      if (odd_one)
        minority.push_back (f);
      sequence->addFrame (odd_one != torus_mostly ? wobblingTorus (f) : breathingEllipsoid (f, rng, 3));
    }
    TopologySegmenter segmenter;
    segmenter.setInputSequence (sequence);
    segmenter.setMaximumGlitchFrames (2);  // the majority's runs are two frames long
    std::vector<Interval> intervals;
    segmenter.segment (intervals);
    EXPECT_EQ (intervals, (std::vector<Interval>{{0, 11}})) << "torus mostly: " << torus_mostly;
    EXPECT_EQ (segmenter.getGlitchFrames (), minority) << "torus mostly: " << torus_mostly;
  }

  // Tied (an ellipsoid, then a torus): no majority tells the glitch, so the change cuts.
  std::mt19937 rng (17);
  auto tied = std::make_shared<MeshSequence> ();
  tied->addFrame (breathingEllipsoid (0, rng, 3));
  tied->addFrame (wobblingTorus (1));
  TopologySegmenter segmenter;
  segmenter.setInputSequence (tied);
  std::vector<Interval> intervals;
  segmenter.segment (intervals);
  EXPECT_EQ (intervals, (std::vector<Interval>{{0, 0}, {1, 1}}));
  EXPECT_TRUE (segmenter.getGlitchFrames ().empty ());
}

TEST (TopologySegmenter, AThrowingProgressCallbackCancelsAndReachesTheCaller)
{
  // The callback runs on the worker threads: its exception must come back to the caller, not
  // end the program.
  TopologySegmenter segmenter;
  segmenter.setInputSequence (sequenceWithTorusSpan (12, -1, -1));
  segmenter.setThreads (2);
  segmenter.setProgressCallback ([] (const Progress& p) {
    if (p.done == 3)
      throw std::runtime_error ("cancelled");
  });
  std::vector<Interval> intervals;
  EXPECT_THROW (segmenter.segment (intervals), std::runtime_error);
}

TEST (TopologySegmenter, ASingleFrameIsOneInterval)
{
  TopologySegmenter segmenter;
  segmenter.setInputSequence (sequenceWithTorusSpan (1, -1, -1));
  std::vector<Interval> intervals;
  segmenter.segment (intervals);
  ASSERT_EQ (intervals.size (), 1u);
  EXPECT_EQ (intervals[0], (Interval{0, 0}));
  EXPECT_TRUE (segmenter.getCorrelations ().empty ());
}

TEST (TopologySegmenter, RejectsEmptyInputNamingTheFrame)
{
  TopologySegmenter segmenter;
  std::vector<Interval> intervals;
  EXPECT_THROW (segmenter.segment (intervals), KinematicsException);

  auto sequence = std::make_shared<MeshSequence> ();
  sequence->addFrame (synthetic::makeIcosphere (1.0, 2), "a.ply");
  sequence->addFrame (TriangleMesh (), "b.ply");
  segmenter.setInputSequence (sequence);
  try
  {
    segmenter.segment (intervals);
    FAIL () << "expected an exception";
  }
  catch (const KinematicsException& e)
  {
    EXPECT_EQ (e.file (), "b.ply");
    EXPECT_EQ (e.frame (), 1);
  }
  segmenter.setInputSequence (sequenceWithTorusSpan (3, -1, -1));
  segmenter.setHistogramBins (1);
  EXPECT_THROW (segmenter.segment (intervals), KinematicsException);
}

// A large jump in shape for one frame (a rig's test pose): mu's histogram changes as sharply
// as at a topology change. With a new triangulation per frame the mu rule cuts there, as the
// paper's rule does; with one connectivity the frames are one surface, whose topology cannot
// change, and nothing is cut.
TEST (TopologySegmenter, FramesOfOneConnectivityAreNeverCutByMu)
{
  const auto jumpingEllipsoid = [] (bool fixed_connectivity) {
    auto sequence = std::make_shared<MeshSequence> ();
    for (int f = 0; f < 24; ++f)
    {
      const TriangleMesh sphere = synthetic::makeIcosphere (1.0, fixed_connectivity ? 3 : 3 + f % 2);
      Vertices v = sphere.vertices ();
      const double stretch = f == 12 ? 6.0 : 2.0 + 0.05 * std::sin (0.4 * f);
      v.col (0) *= stretch;
      sequence->addFrame (sphere.withVertices (v));
    }
    return sequence;
  };
  TopologySegmenter retriangulated;
  retriangulated.setInputSequence (jumpingEllipsoid (false));
  std::vector<Interval> intervals;
  retriangulated.segment (intervals);
  ASSERT_GT (intervals.size (), 1u) << "the jump does not look like a topology change to mu: the test checks nothing";

  TopologySegmenter one_surface;
  one_surface.setInputSequence (jumpingEllipsoid (true));
  one_surface.segment (intervals);
  EXPECT_EQ (intervals.size (), 1u);
  EXPECT_LT (one_surface.getCorrelations ()[11], 1.0 - one_surface.getMinimumDrop ());
}
