// Step II end to end on generated bodies: leaf counts (5.1), leaf tracking (eq. 3), and the
// accuracy bars of issue 4 (correspondence error on re-triangulated fixed-connectivity
// sequences, distance to the target surface on varying-connectivity ones). The seeds here
// were not used to choose any parameter.
#include <pcl/kinematics/alignment/geodesic_aligner.h>
#include <pcl/kinematics/common/statistics.h>
#include <pcl/kinematics/alignment/leaf_detection.h>
#include <pcl/kinematics/alignment/surface_projection.h>
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/geodesic/mu_function.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include "align_as_one.h"
#include "retriangulate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

using namespace pcl::kinematics;

namespace {

constexpr int kResolution = 64;
// The generator spreads its motion over the whole sequence; the tests take the first kWindow
// frames of a 60-frame one, so that frame-to-frame motion is that of a 60-frame sweep (3D video
// is assumed to move little between frames, section 5.1).
constexpr int kFrames = 60;
constexpr int kWindow = 16;

synthetic::SyntheticSequence
generate (const std::string& preset, std::uint64_t seed, bool fixed, double noise = 0.0, int frames = kFrames)
{
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset (preset);
  generator.setFrameCount (frames);
  generator.setSeed (seed);
  generator.setResolution (kResolution);
  generator.setFixedConnectivity (fixed);
  generator.setNoise (noise);
  synthetic::SyntheticSequence sequence;
  generator.generate (sequence);
  return sequence;
}

/** The first \a count frames of \a sequence. */
MeshSequence::Ptr
window (const synthetic::SyntheticSequence& sequence, int count = kWindow)
{
  auto frames = std::make_shared<MeshSequence> ();
  for (int f = 0; f < std::min (count, sequence.frames.size ()); ++f)
    frames->addFrame (sequence.frames[f]);
  return frames;
}

/** The tips of the ground-truth skeleton: joints with one bone. */
std::vector<int>
tipJoints (const Skeleton& skeleton)
{
  std::vector<int> tips;
  for (int j = 0; j < skeleton.jointCount (); ++j)
    if (skeleton.degree (j) == 1)
      tips.push_back (j);
  return tips;
}

double
mean (const std::vector<double>& values)
{
  double sum = 0.0;
  for (const double v : values)
    sum += v;
  return values.empty () ? 0.0 : sum / static_cast<double> (values.size ());
}

}  // namespace

// --- 5.1: leaf detection -------------------------------------------------------------------

class LeafCounts : public ::testing::TestWithParam<std::string>
{};

TEST_P (LeafCounts, EveryTipAndNothingElseInMostFrames)
{
  const synthetic::SyntheticSequence sequence = generate (GetParam (), 101, false);
  const std::vector<int> tips = tipJoints (sequence.ground_truth);
  const double diagonal = *sequence.ground_truth.bbox_diagonal;
  LeafDetector detector;
  int right = 0;
  const int frame_count = kWindow;
  for (int f = 0; f < frame_count; ++f)
  {
    MuFunction mu_function;
    mu_function.setInputMesh (sequence.frames[f]);
    Eigen::VectorXd mu;
    mu_function.compute (mu);
    std::vector<LeafCandidate> leaves;
    detector.detect (sequence.frames[f], mu, leaves);
    // Each leaf must sit on a different tip: within 8% of the diagonal of a tip joint (the
    // surface extends past the joint by the limb's radius).
    std::vector<bool> used (tips.size (), false);
    bool on_tips = leaves.size () == tips.size ();
    for (const LeafCandidate& leaf : leaves)
    {
      int best = -1;
      double best_distance = 1e30;
      for (std::size_t k = 0; k < tips.size (); ++k)
      {
        const double d = (sequence.frames[f].vertex (leaf.vertex) - *sequence.ground_truth.positions[f][tips[k]]).norm ();
        if (d < best_distance)
        {
          best_distance = d;
          best = static_cast<int> (k);
        }
      }
      if (best < 0 || used[best] || best_distance > 0.08 * diagonal)
        on_tips = false;
      else
        used[best] = true;
    }
    right += on_tips ? 1 : 0;
    if (!on_tips)
      std::printf ("[ figures  ] %s frame %d: %zu leaves for %zu tips\n", GetParam ().c_str (), f, leaves.size (),
                   tips.size ());
  }
  std::printf ("[ figures  ] %s: %zu tips, right leaves in %d of %d frames\n", GetParam ().c_str (), tips.size (), right,
               frame_count);
  EXPECT_GE (right, static_cast<int> (std::ceil (0.95 * frame_count)));
}

INSTANTIATE_TEST_SUITE_P (Presets, LeafCounts, ::testing::Values ("human", "quadruped", "octopus", "snake"));

TEST (LeafDetector, NoiseBumpsAreNotLeaves)
{
  // A sphere has one maximum of mu per noise bump; none is prominent enough to be a leaf
  // except (at most) the global maximum.
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 4);
  std::mt19937 rng (5);
  std::normal_distribution<double> normal (0.0, 0.01);
  Vertices noisy = sphere.vertices ();
  for (Eigen::Index v = 0; v < noisy.rows (); ++v)
    noisy.row (v) *= 1.0 + normal (rng);
  const TriangleMesh mesh = sphere.withVertices (noisy);
  MuFunction mu_function;
  mu_function.setInputMesh (mesh);
  Eigen::VectorXd mu;
  mu_function.compute (mu);
  const std::vector<LeafCandidate> maxima = muMaxima (mesh, normalizeMu (mesh, mu));
  EXPECT_GT (maxima.size (), 5u);  // the bumps are there ...
  std::vector<LeafCandidate> leaves;
  LeafDetector ().detect (mesh, mu, leaves);
  EXPECT_LE (leaves.size (), 1u);  // ... but are not leaves
}

TEST (LeafDetector, RejectsBadInput)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 2);
  std::vector<LeafCandidate> leaves;
  EXPECT_THROW (LeafDetector ().detect (sphere, Eigen::VectorXd::Ones (3), leaves), KinematicsException);
  Eigen::VectorXd mu = Eigen::VectorXd::Ones (sphere.vertexCount ());
  mu[4] = std::nan ("");
  EXPECT_THROW (LeafDetector ().detect (sphere, mu, leaves), KinematicsException);
  EXPECT_THROW (LeafDetector ().setRadius (-1.0), KinematicsException);
  EXPECT_THROW (LeafDetector ().setMinimumProminence (std::nan ("")), KinematicsException);
}

// --- eq. (3): tracking ---------------------------------------------------------------------

TEST (TrackLeaves, MutualNearestWithAgreeingNormals)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 3);
  // The two poles of the sphere: the vertices of largest and smallest z.
  int top = 0, bottom = 0;
  for (int v = 0; v < sphere.vertexCount (); ++v)
  {
    if (sphere.vertex (v).z () > sphere.vertex (top).z ())
      top = v;
    if (sphere.vertex (v).z () < sphere.vertex (bottom).z ())
      bottom = v;
  }
  // Frame 1 is frame 0 shifted a little: both leaves follow. Frame 2 offers only the bottom
  // pole as a candidate: the top leaf's nearest candidate is then the bottom pole, which is
  // not mutual (the bottom leaf is nearer to it), so the top leaf is lost at frame 2.
  Vertices shifted = sphere.vertices ();
  shifted.col (0).array () += 0.05;
  const TriangleMesh moved = sphere.withVertices (shifted);
  const std::vector<const TriangleMesh*> frames = {&sphere, &moved, &moved};
  const std::vector<LeafTrack> tracks = trackLeaves (frames, {{top, bottom}, {top, bottom}, {bottom}});
  ASSERT_EQ (tracks.size (), 2u);
  EXPECT_EQ (tracks[0].lost_at, 2);
  EXPECT_EQ (tracks[1].lost_at, -1);
  EXPECT_EQ (tracks[1].vertices, (std::vector<int>{bottom, bottom, bottom}));

  // A candidate whose normal points the other way (the surface turned inside out) is refused.
  Vertices flipped = sphere.vertices ();
  flipped.col (2) *= -1.0;  // mirrors the sphere: the top pole's normal now points down
  const TriangleMesh mirrored (flipped, sphere.faces ());
  const std::vector<const TriangleMesh*> mirror_frames = {&sphere, &mirrored};
  const std::vector<LeafTrack> mirror_tracks = trackLeaves (mirror_frames, {{top}, {bottom}});
  ASSERT_EQ (mirror_tracks.size (), 1u);
  EXPECT_EQ (mirror_tracks[0].lost_at, 1);

  // Bridged: where its candidate is missing (frame 2) the top leaf takes the vertex nearest to
  // its last one, and the candidate that comes back in frame 3 continues the track.
  const std::vector<const TriangleMesh*> four = {&sphere, &moved, &moved, &moved};
  const std::vector<LeafTrack> bridged = trackLeaves (four, {{top, bottom}, {top, bottom}, {bottom}, {top, bottom}}, {}, 1);
  ASSERT_EQ (bridged.size (), 2u);
  EXPECT_EQ (bridged[0].lost_at, -1);
  EXPECT_EQ (bridged[0].vertices, (std::vector<int>{top, top, top, top}));
  EXPECT_EQ (bridged[0].bridged, (std::vector<int>{2}));
  EXPECT_TRUE (bridged[1].bridged.empty ());
  // A gap longer than the bridge loses the leaf at the first frame beyond the bridge.
  const std::vector<const TriangleMesh*> five = {&sphere, &moved, &moved, &moved, &moved};
  const std::vector<LeafTrack> too_long =
      trackLeaves (five, {{top, bottom}, {top, bottom}, {bottom}, {bottom}, {top, bottom}}, {}, 1);
  EXPECT_EQ (too_long[0].lost_at, 3);
  EXPECT_THROW (trackLeaves (four, {{top}, {top}, {top}, {top}}, {}, -1), KinematicsException);
}

TEST (TrackLeaves, AFastTipKeepsItsOwnCandidateAfterTheOthersArePaired)
{
  // Tip a (the top pole) jumps 60 degrees in one frame, farther than the 20 degrees to tip b,
  // which stays. a's nearest candidate is then b's, which the paper's round gives to b; the
  // next round pairs a with the candidate that is left (a hand leaving the head it touched).
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 3);
  const auto vertexAt = [&] (double degrees, double side) {
    int best = -1;
    for (int v = 0; v < sphere.vertexCount (); ++v)
      if (sphere.vertex (v).x () * side > 0.0 &&
          (best < 0 || std::abs (sphere.vertex (v).z () - std::cos (degrees * M_PI / 180.0)) <
                           std::abs (sphere.vertex (best).z () - std::cos (degrees * M_PI / 180.0))))
        best = v;
    return best;
  };
  int a = 0;
  for (int v = 0; v < sphere.vertexCount (); ++v)
    if (sphere.vertex (v).z () > sphere.vertex (a).z ())
      a = v;
  const int b = vertexAt (20.0, 1.0);
  const int c = vertexAt (60.0, -1.0);
  ASSERT_LT ((sphere.vertex (a) - sphere.vertex (b)).norm (), (sphere.vertex (a) - sphere.vertex (c)).norm ());
  const std::vector<const TriangleMesh*> frames = {&sphere, &sphere};
  const std::vector<LeafTrack> tracks = trackLeaves (frames, {{a, b}, {c, b}});
  ASSERT_EQ (tracks.size (), 2u);
  EXPECT_EQ (tracks[0].lost_at, -1);
  EXPECT_EQ (tracks[0].vertices, (std::vector<int>{a, c}));
  EXPECT_EQ (tracks[1].vertices, (std::vector<int>{b, b}));

  // The later rounds still refuse a candidate whose normal points the other way.
  const int behind = vertexAt (120.0, -1.0);
  const std::vector<LeafTrack> refused = trackLeaves (frames, {{a, b}, {behind, b}});
  EXPECT_EQ (refused[0].lost_at, 1);
  EXPECT_EQ (refused[1].lost_at, -1);
}

// --- the aligner ---------------------------------------------------------------------------

/** Issue 4, first bar: a fixed-connectivity sequence (so the true correspondence is known)
  * with every frame re-triangulated independently. The error of a reference vertex is the
  * distance from its deformed position to where its point of the surface really went; one
  * error per reference vertex and frame, in fractions of the diagonal. The interval is the
  * first \a used of \a generated frames.
  */
std::vector<double>
retriangulatedCorrespondenceErrors (const std::string& preset, int seed, int generated, int used,
                                    GeodesicAligner aligner = GeodesicAligner ())
{
  const synthetic::SyntheticSequence truth = generate (preset, static_cast<std::uint64_t> (seed), true, 0.0, generated);
  std::mt19937 rng (static_cast<unsigned> (seed));
  std::vector<test::Retriangulated> frames;
  auto input = std::make_shared<MeshSequence> ();
  for (int f = 0; f < used; ++f)
  {
    frames.push_back (test::retriangulate (truth.frames[f], rng));
    input->addFrame (frames.back ().mesh);
  }
  EXPECT_FALSE (input->sharesConnectivity ());
  const std::vector<AlignedInterval> aligned = test::alignAsOneInterval (input, aligner);
  if (aligned.size () != 1u)
  {
    ADD_FAILURE () << aligned.size () << " intervals instead of one";
    return {1.0};
  }
  const AlignedInterval& result = aligned[0];
  EXPECT_TRUE (result.deformed);
  EXPECT_EQ (result.leaves.size (), tipJoints (truth.ground_truth).size ());

  const double diagonal = truth.frames[0].boundingBoxDiagonal ();
  const test::Retriangulated& reference = frames[result.reference_frame];
  std::vector<double> errors;
  for (int f = 0; f < used; ++f)
    for (int v = 0; v < reference.mesh.vertexCount (); ++v)
    {
      const Eigen::Vector3d where = test::truePosition (reference, v, truth.frames[f]);
      errors.push_back ((result.frames[f].vertex (v) - where).norm () / diagonal);
    }
  std::printf ("[ figures  ] %s seed %d, %d of %d frames: correspondence error mean %.3f%% median %.3f%% p90 %.3f%% "
               "of the diagonal; mean residual %.3f%%\n",
               preset.c_str (), seed, used, generated, 100.0 * mean (errors), 100.0 * percentile (errors, 0.5),
               100.0 * percentile (errors, 0.9), 100.0 * mean (result.residuals) / diagonal);
  return errors;
}

class RetriangulatedCorrespondence : public ::testing::TestWithParam<std::pair<std::string, int>>
{};

/** The bars on kWindow frames of a kFrames motion. */
TEST_P (RetriangulatedCorrespondence, MeanErrorUnderOnePercentMedianUnderHalf)
{
  const auto [preset, seed] = GetParam ();
  const std::vector<double> errors = retriangulatedCorrespondenceErrors (preset, seed, kFrames, kWindow);
  EXPECT_LE (mean (errors), 0.01);
  EXPECT_LE (percentile (errors, 0.5), 0.005);
}

/** A whole 40-frame sweep, as long as the end-to-end tests' sequences: the poses far from
  * the reference count too. Nearest coordinates alone let the human's torso slide round by
  * 4-5% of the diagonal there (mean error 2%); the mean bar must hold all the same.
  */
TEST_P (RetriangulatedCorrespondence, MeanErrorUnderOnePercentOverAWholeSweep)
{
  const auto [preset, seed] = GetParam ();
  const std::vector<double> errors = retriangulatedCorrespondenceErrors (preset, seed + 10, 40, 40);
  EXPECT_LE (mean (errors), 0.01);
}

/** Compressed coordinates (near leaves weigh more) keep the whole-sweep bar. */
TEST_P (RetriangulatedCorrespondence, CompressedCoordinatesKeepTheWholeSweepUnderOnePercent)
{
  const auto [preset, seed] = GetParam ();
  GeodesicAligner aligner;
  aligner.setCoordinateCompression (0.3);
  const std::vector<double> errors = retriangulatedCorrespondenceErrors (preset, seed + 20, 40, 40, aligner);
  EXPECT_LE (mean (errors), 0.01);
}

TEST (SoftenedBendScales, SoftenAboveTheMedianBendByItsSquaredRatio)
{
  Eigen::VectorXd bend (7);
  bend << 0.01, 0.02, 0.02, 0.04, 0.08, 0.2, 4.0;  // median 0.04
  const Eigen::VectorXd scales = softenedBendScales (bend);
  ASSERT_EQ (scales.size (), 7);
  for (int e = 0; e < 4; ++e)
    EXPECT_EQ (scales[e], 1.0) << "edge " << e;
  EXPECT_NEAR (scales[4], 0.25, 1e-12);
  EXPECT_NEAR (scales[5], kSmallestBendScale, 1e-12);  // 0.04 would be below the floor
  EXPECT_NEAR (scales[6], kSmallestBendScale, 1e-12);
  // A surface that did not bend anywhere stays as it is.
  EXPECT_EQ (softenedBendScales (Eigen::VectorXd::Zero (5)), Eigen::VectorXd::Ones (5));
  EXPECT_EQ (softenedBendScales (Eigen::VectorXd ()).size (), 0);
}

/** Rigidity reweighting (beyond the paper) against one alignment, over a whole sweep: the
  * reference bends at its joints, not all along its limbs, so its points stay nearer to where
  * they really went.
  */
TEST_P (RetriangulatedCorrespondence, RigidityPassLowersTheErrorOverAWholeSweep)
{
  const auto [preset, seed] = GetParam ();
  GeodesicAligner once;
  once.setRigidityPasses (0);
  EXPECT_THROW (once.setRigidityPasses (-1), KinematicsException);
  const double error_once = mean (retriangulatedCorrespondenceErrors (preset, seed + 30, 40, 40, once));
  const double error = mean (retriangulatedCorrespondenceErrors (preset, seed + 30, 40, 40));
  std::printf ("[ figures  ] %s: mean correspondence error %.3f%% with %d rigidity pass(es), %.3f%% without\n",
               preset.c_str (), 100.0 * error, GeodesicAligner ().getRigidityPasses (), 100.0 * error_once);
  EXPECT_LT (error, error_once);
}

/** Over-relaxed closest-point rounds (beyond the paper) against plain ones, over a whole sweep:
  * the rounds converge linearly, so the longer steps end nearer to where the points went. */
TEST_P (RetriangulatedCorrespondence, OverRelaxedRoundsLowerTheErrorOverAWholeSweep)
{
  const auto [preset, seed] = GetParam ();
  GeodesicAligner plain;
  plain.setRefinementRelaxation (1.0);
  for (const double wrong : {0.0, -1.0, 2.0, std::numeric_limits<double>::quiet_NaN ()})
    EXPECT_THROW (plain.setRefinementRelaxation (wrong), KinematicsException) << wrong;
  GeodesicAligner relaxed;
  relaxed.setRefinementRelaxation (1.8);
  const double error_plain = mean (retriangulatedCorrespondenceErrors (preset, seed + 40, 40, 40, plain));
  const double error = mean (retriangulatedCorrespondenceErrors (preset, seed + 40, 40, 40, relaxed));
  std::printf ("[ figures  ] %s: mean correspondence error %.3f%% with relaxation 1.8, %.3f%% with 1\n",
               preset.c_str (), 100.0 * error, 100.0 * error_plain);
  EXPECT_LT (error, error_plain);
}

/** An interval too short for the pass is aligned once: the same result as without it, while a
  * long enough one changes. */
TEST (GeodesicAligner, AShortIntervalIsAlignedOnce)
{
  const synthetic::SyntheticSequence sequence = generate ("human", 271, false);
  const MeshSequence::Ptr frames = window (sequence, kRigidityPassMinimumFrames);
  const auto alignedFrames = [&] (int last, int passes) {
    GeodesicAligner aligner;
    aligner.setInputSequence (frames);
    aligner.setIntervals ({{0, last}});
    aligner.setRigidityPasses (passes);
    Progress final_report;
    aligner.setProgressCallback ([&] (const Progress& p) { final_report = p; });
    std::vector<AlignedInterval> aligned;
    aligner.align (aligned);
    EXPECT_EQ (final_report.done, final_report.total) << "frames 0-" << last << ", " << passes << " passes";
    return aligned.at (0).frames;
  };
  const auto largestDifference = [] (const MeshSequence& a, const MeshSequence& b) {
    double largest = 0.0;
    for (int f = 0; f < a.size (); ++f)
      largest = std::max (largest, (a[f].vertices () - b[f].vertices ()).cwiseAbs ().maxCoeff ());
    return largest;
  };
  const int short_last = kRigidityPassMinimumFrames - 2;
  EXPECT_EQ (largestDifference (alignedFrames (short_last, 0), alignedFrames (short_last, 1)), 0.0);
  const int long_last = kRigidityPassMinimumFrames - 1;
  EXPECT_GT (largestDifference (alignedFrames (long_last, 0), alignedFrames (long_last, 1)), 1e-6);
}

INSTANTIATE_TEST_SUITE_P (Bodies, RetriangulatedCorrespondence,
                          ::testing::Values (std::make_pair (std::string ("human"), 232),
                                             std::make_pair (std::string ("quadruped"), 233),
                                             std::make_pair (std::string ("octopus"), 234)));

/** Issue 4, second bar: varying connectivity, the deformed reference against each frame's own
  * surface, measured independently of the aligner's own residual.
  */
class VaryingConnectivity : public ::testing::TestWithParam<std::tuple<std::string, int, double>>
{};

TEST_P (VaryingConnectivity, DeformedReferenceLiesOnEveryFrame)
{
  const auto [preset, seed, noise] = GetParam ();
  const synthetic::SyntheticSequence sequence = generate (preset, static_cast<std::uint64_t> (seed), false, noise);
  const MeshSequence::Ptr input = window (sequence);
  GeodesicAligner aligner;  // kept: its per-frame leaf counts are checked below
  aligner.setInputSequence (input);
  std::vector<AlignedInterval> aligned;
  aligner.align (aligned);
  ASSERT_EQ (aligned.size (), 1u);
  const AlignedInterval& result = aligned[0];
  for (const std::string& warning : result.warnings)
    std::printf ("[ warning  ] %s\n", warning.c_str ());
  ASSERT_EQ (result.frames.size (), input->size ());
  EXPECT_TRUE (result.frames.sharesConnectivity ());
  const std::size_t tips = tipJoints (sequence.ground_truth).size ();
  EXPECT_EQ (result.leaves.size (), tips);
  int right = 0;
  for (const int count : aligner.getLeafCounts ())
    right += count == static_cast<int> (tips) ? 1 : 0;
  EXPECT_GE (right, static_cast<int> (std::ceil (0.95 * input->size ())));

  const double diagonal = sequence.frames[0].boundingBoxDiagonal ();
  std::vector<double> distances;
  double worst = 0.0;
  for (int f = 0; f < input->size (); ++f)
  {
    SurfaceProjection projection;
    projection.setInputMesh ((*input)[f]);
    const double d = projection.meanDistance (result.frames[f].vertices ()) / diagonal;
    distances.push_back (d);
    worst = std::max (worst, d);
    EXPECT_NEAR (result.residuals[f] / diagonal, d, 1e-9);
  }
  std::printf ("[ figures  ] %s seed %d noise %.3f: leaves %zu (right count in %d/%d frames), distance to target "
               "mean %.3f%% worst frame %.3f%% of the diagonal\n",
               preset.c_str (), seed, noise, result.leaves.size (), right, input->size (), 100.0 * mean (distances),
               100.0 * worst);
  EXPECT_LE (mean (distances), noise > 0.0 ? 0.008 : 0.005);
  // The reference frame is the input itself.
  EXPECT_EQ (result.reference_frame, (input->size () - 1) / 2);
  EXPECT_TRUE (result.frames[result.reference_frame].vertices ().isApprox ((*input)[result.reference_frame].vertices ()));
}

INSTANTIATE_TEST_SUITE_P (Bodies, VaryingConnectivity,
                          ::testing::Values (std::make_tuple (std::string ("human"), 313, 0.0),
                                             std::make_tuple (std::string ("octopus"), 314, 0.0),
                                             std::make_tuple (std::string ("human"), 315, 0.005),
                                             std::make_tuple (std::string ("quadruped"), 316, 0.005)));

TEST (GeodesicAligner, AGlitchFrameIsNeverTheReference)
{
  const synthetic::SyntheticSequence sequence = generate ("quadruped", 405, true);
  GeodesicAligner aligner;
  aligner.setInputSequence (window (sequence, 8));
  aligner.setIntervals ({{0, 2}, {3, 7}});
  aligner.setGlitchFrames ({1, 5, 4});  // the middles of both intervals, and the next frame of the second
  std::vector<AlignedInterval> aligned;
  aligner.align (aligned);
  ASSERT_EQ (aligned.size (), 2u);
  EXPECT_EQ (aligned[0].reference_frame, 0);  // nearest the middle, the earlier of two
  EXPECT_EQ (aligned[1].reference_frame, 6);
  for (const Leaf& leaf : aligned[1].leaves)
    EXPECT_EQ (leaf.reference_vertex, leaf.track[3]);
}

TEST (GeodesicAligner, SharedConnectivityIsPassedThrough)
{
  const synthetic::SyntheticSequence sequence = generate ("quadruped", 404, true);
  const MeshSequence::Ptr input = window (sequence, 6);
  ASSERT_TRUE (input->sharesConnectivity ());
  GeodesicAligner aligner;
  aligner.setInputSequence (input);
  aligner.setIntervals ({{0, 2}, {3, 5}});
  std::vector<Progress> reports;
  aligner.setProgressCallback ([&] (const Progress& p) { reports.push_back (p); });
  std::vector<AlignedInterval> aligned;
  aligner.align (aligned);
  ASSERT_EQ (aligned.size (), 2u);
  for (const AlignedInterval& result : aligned)
  {
    EXPECT_FALSE (result.deformed);
    EXPECT_EQ (result.frames.size (), 3);
    EXPECT_EQ (result.residuals, std::vector<double> (3, 0.0));
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ (result.frames[i].vertices (), (*input)[result.interval.begin + i].vertices ());
    EXPECT_EQ (result.reference_frame, result.interval.begin + 1);
    EXPECT_EQ (result.leaves.size (), 6u);
    for (const Leaf& leaf : result.leaves)
    {
      EXPECT_EQ (leaf.track.size (), 3u);
      EXPECT_EQ (leaf.reference_vertex, leaf.track[1]);
    }
  }
  ASSERT_FALSE (reports.empty ());
  EXPECT_EQ (reports.back ().stage, "alignment");
  EXPECT_EQ (reports.back ().done, reports.back ().total);
}

TEST (GeodesicAligner, ALeafMissingMidIntervalIsBridgedOrDroppedAndReported)
{
  // In frame 3 the least prominent leaf's extremity is turned into a valley: mu above the
  // saddle where that extremity joins the rest is mirrored below it, so the tip is no local
  // maximum there (nor is any other point of that extremity).
  const synthetic::SyntheticSequence sequence = generate ("human", 405, false);
  const MeshSequence::Ptr input = window (sequence, 6);
  std::vector<Eigen::VectorXd> mu;
  for (int f = 0; f < input->size (); ++f)
  {
    MuFunction mu_function;
    mu_function.setInputMesh ((*input)[f]);
    mu.emplace_back ();
    mu_function.compute (mu.back ());
  }
  const TriangleMesh& frame = (*input)[3];
  std::vector<LeafCandidate> leaves;
  LeafDetector ().detect (frame, mu[3], leaves);
  ASSERT_EQ (leaves.size (), 5u);
  LeafCandidate target = leaves.front ();
  for (const LeafCandidate& leaf : leaves)
    if (leaf.prominence < target.prominence)
      target = leaf;
  const Eigen::VectorXd normalized = normalizeMu (frame, mu[3]);
  const double saddle = target.mu - target.prominence;
  // normalized = (mu - min) / max over the one component: the saddle in mu's own units.
  const double raw_saddle = mu[3].minCoeff () + saddle * mu[3].maxCoeff ();
  const double reach = 0.3 * frame.boundingBoxDiagonal ();
  for (int v = 0; v < frame.vertexCount (); ++v)
    if (normalized[v] > saddle && (frame.vertex (v) - frame.vertex (target.vertex)).norm () < reach)
      mu[3][v] = raw_saddle - (mu[3][v] - raw_saddle);
  LeafDetector ().detect (frame, mu[3], leaves);
  ASSERT_EQ (leaves.size (), 4u);
  const auto reports = [] (const AlignedInterval& interval, const std::string& text) {
    return std::any_of (interval.warnings.begin (), interval.warnings.end (),
                        [&] (const std::string& w) { return w.find (text) != std::string::npos; });
  };
  GeodesicAligner aligner;
  aligner.setInputSequence (input);
  aligner.setMu (mu);
  std::vector<AlignedInterval> aligned;
  // By default the leaf is bridged over the frame, kept, and the report says so.
  aligner.align (aligned);
  ASSERT_EQ (aligned.size (), 1u);
  EXPECT_EQ (aligned[0].leaves.size (), 5u);
  EXPECT_TRUE (reports (aligned[0], "bridged over 1 frames (first: frame 3)"));
  EXPECT_EQ (aligned[0].frames.size (), 6);
  // The paper's tracking loses it at frame 3 and drops it from the interval.
  aligner.setMaxBridgedFrames (0);
  aligner.align (aligned);
  ASSERT_EQ (aligned.size (), 1u);
  EXPECT_EQ (aligned[0].leaves.size (), 4u);
  EXPECT_TRUE (reports (aligned[0], "lost at frame 3"));
  EXPECT_EQ (aligned[0].frames.size (), 6);
}

TEST (GeodesicAligner, TooFewLeavesAndPiecesAreDiagnosedNotFatal)
{
  // Two spheres side by side that grow a little: no extremity, two pieces per frame.
  auto input = std::make_shared<MeshSequence> ();
  for (int f = 0; f < 3; ++f)
  {
    const TriangleMesh a = synthetic::makeIcosphere (1.0 + 0.01 * f, 3 + (f % 2));
    Vertices vertices (2 * a.vertexCount (), 3);
    vertices.topRows (a.vertexCount ()) = a.vertices ();
    vertices.bottomRows (a.vertexCount ()) = a.vertices ();
    vertices.bottomRows (a.vertexCount ()).col (0).array () += 3.0;
    Faces faces (2 * a.faceCount (), 3);
    faces.topRows (a.faceCount ()) = a.faces ();
    faces.bottomRows (a.faceCount ()) = a.faces ().array () + a.vertexCount ();
    input->addFrame (TriangleMesh (vertices, faces));
  }
  const std::vector<AlignedInterval> aligned = test::alignAsOneInterval (input);
  ASSERT_EQ (aligned.size (), 1u);
  const AlignedInterval& result = aligned[0];
  bool few = false, pieces = false;
  for (const std::string& warning : result.warnings)
  {
    few = few || warning.find ("by closest points alone") != std::string::npos;
    pieces = pieces || warning.find ("2 pieces") != std::string::npos;
  }
  EXPECT_TRUE (few);
  EXPECT_TRUE (pieces);
  ASSERT_EQ (result.frames.size (), 3);
  for (int f = 0; f < 3; ++f)
  {
    SurfaceProjection projection;
    projection.setInputMesh ((*input)[f]);
    EXPECT_LT (projection.meanDistance (result.frames[f].vertices ()), 0.01);
  }
}

TEST (GeodesicAligner, RejectsBadInput)
{
  GeodesicAligner aligner;
  std::vector<AlignedInterval> aligned;
  EXPECT_THROW (aligner.align (aligned), KinematicsException);
  auto input = std::make_shared<MeshSequence> ();
  input->addFrame (synthetic::makeIcosphere (1.0, 1));
  input->addFrame (synthetic::makeIcosphere (1.0, 2));
  aligner.setInputSequence (input);
  aligner.setIntervals ({{0, 2}});
  EXPECT_THROW (aligner.align (aligned), KinematicsException);
  aligner.setIntervals ({});
  aligner.setMu ({Eigen::VectorXd::Ones (3)});
  EXPECT_THROW (aligner.align (aligned), KinematicsException);
  EXPECT_THROW (aligner.setArapIterations (0), KinematicsException);
  EXPECT_THROW (aligner.setConstraintWeight (-1.0), KinematicsException);
  EXPECT_THROW (aligner.setRefinementRounds (-1), KinematicsException);
  EXPECT_THROW (aligner.setTrackingProminenceRatio (0.0), KinematicsException);
  EXPECT_THROW (aligner.setGuessWeight (-1.0), KinematicsException);
  EXPECT_THROW (aligner.setMaxBridgedFrames (-1), KinematicsException);
  EXPECT_THROW (aligner.setGuessWeight (std::nan ("")), KinematicsException);
  EXPECT_THROW (aligner.setCoordinateCompression (-0.1), KinematicsException);
  EXPECT_THROW (aligner.setCoordinateCompression (std::nan ("")), KinematicsException);
}

TEST (SurfaceProjection, ClosestPointsOnASphere)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 4);
  SurfaceProjection projection;
  projection.setInputMesh (sphere);
  Vertices points (3, 3);
  points << 0.0, 0.0, 2.0, 0.3, -0.2, 0.1, 0.577, 0.577, 0.577;
  Vertices closest;
  Eigen::VectorXd distances;
  projection.project (points, closest, &distances);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR (closest.row (i).norm (), 1.0, 2e-3);
    EXPECT_NEAR (distances[i], std::abs (points.row (i).norm () - 1.0), 2e-3);
  }
  // Warm-started searches from the vertices found for nearby points give the same answer on
  // this convex surface, and a missing hint falls back to the tree.
  std::mt19937 rng (3);
  std::normal_distribution<double> normal (0.0, 1.0);
  Vertices cloud (200, 3), moved (200, 3);
  for (int i = 0; i < 200; ++i)
  {
    const Eigen::Vector3d d = Eigen::Vector3d (normal (rng), normal (rng), normal (rng)).normalized ();
    cloud.row (i) = (1.05 * d).transpose ();
    moved.row (i) = (0.97 * (d + 0.03 * Eigen::Vector3d (normal (rng), normal (rng), normal (rng))).normalized ()).transpose ();
  }
  Vertices first, warm, cold;
  std::vector<int> hints (200, -1);
  hints[7] = 1 << 30;
  projection.projectFrom (cloud, hints, first);
  EXPECT_TRUE (std::all_of (hints.begin (), hints.end (), [&] (int h) { return h >= 0 && h < sphere.vertexCount (); }));
  projection.projectFrom (moved, hints, warm);
  projection.project (moved, cold);
  EXPECT_LT ((warm - cold).cwiseAbs ().maxCoeff (), 1e-12);
  std::vector<int> wrong_size (3, -1);
  EXPECT_THROW (projection.projectFrom (moved, wrong_size, warm), KinematicsException);

  const Eigen::Vector3d q = closestPointOnTriangle (Eigen::Vector3d (0.25, 0.25, 1.0), Eigen::Vector3d::Zero (),
                                                    Eigen::Vector3d::UnitX (), Eigen::Vector3d::UnitY ());
  EXPECT_TRUE (q.isApprox (Eigen::Vector3d (0.25, 0.25, 0.0)));
}
