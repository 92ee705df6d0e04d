// kinematic_estimate run as a user runs it: on generated frames, on bad input, on bad options.
#include "app_runner.h"
#include "test_data.h"

#include <pcl/kinematics/common/triangle_mesh.h>
#include <pcl/kinematics/io/bvh_io.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/skeleton_io.h>
#include <pcl/kinematics/io/text_file.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>

namespace fs = std::filesystem;
using namespace pcl::kinematics;
using ::testing::HasSubstr;

namespace {

class KinematicEstimate : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    for (const char* program : {"kinematic_estimate", "kinematic_synth"})
      if (!fs::exists (test::appPath (program)))
        GTEST_SKIP () << program << " is not built";
    dir_ = test::makeTempDir (::testing::UnitTest::GetInstance ()->current_test_info ()->name ());
  }

  void
  TearDown () override
  {
    if (!dir_.empty ())
      fs::remove_all (dir_);
  }

  test::AppOutcome
  estimate (const std::string& arguments) const
  {
    return test::runApp ("kinematic_estimate", arguments + " --quiet", dir_);
  }

  /** Frames of a generated snake (quick to make), in dir/frames. */
  fs::path
  makeFrames (const std::string& extra = "") const
  {
    const fs::path frames = dir_ / "frames";
    const auto made = test::runApp ("kinematic_synth", "--preset snake --frames 8 --seed 31 --resolution 64 --quiet " +
                                                           extra + " --output " + frames.string (), dir_);
    EXPECT_EQ (made.exit_code, 0) << made.err;
    return frames;
  }

  static int
  lineCount (const std::string& text)
  {
    return static_cast<int> (std::count (text.begin (), text.end (), '\n'));
  }

  fs::path dir_;
};

}  // namespace

TEST_F (KinematicEstimate, WritesAReportWhoseIntervalsCoverTheSequence)
{
  const fs::path frames = makeFrames ("--contact");
  const auto run = estimate ("--input " + frames.string () + " --output " + (dir_ / "out").string ());
  ASSERT_EQ (run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse (io::readTextFile ((dir_ / "out" / "report.json").string ()));
  EXPECT_EQ (report["frame_count"], 8);
  ASSERT_EQ (report["correlations"].size (), 7u);
  int next = 0;
  for (const auto& interval : report["intervals"])
  {
    EXPECT_EQ (interval[0].get<int> (), next);
    next = interval[1].get<int> () + 1;
  }
  EXPECT_EQ (next, 8);
  // The snake bites its tail: a topology change, found from the surfaces themselves.
  const nlohmann::json truth = nlohmann::json::parse (io::readTextFile ((frames / "ground_truth.json").string ()));
  EXPECT_EQ (report["cut_frames"], truth["topology_changes"]);
  EXPECT_TRUE (report["timings"].contains ("load"));
  EXPECT_TRUE (report["timings"].contains ("topology"));
}

TEST_F (KinematicEstimate, StrayVerticesAndSurfacesAreReportedPerFrame)
{
  // Frame 3 gets two vertices that no triangle uses and a small tetrahedron beside the body.
  const fs::path frames = makeFrames ();
  const fs::path file = frames / "frame_0003.ply";
  const TriangleMesh mesh = io::loadMesh (file.string ());
  const int n = mesh.vertexCount ();
  Vertices vertices (n + 6, 3);
  vertices.topRows (n) = mesh.vertices ();
  const Eigen::RowVector3d beside = mesh.vertices ().colwise ().maxCoeff () + Eigen::RowVector3d::Constant (0.5);
  vertices.bottomRows (6) << beside, beside + Eigen::RowVector3d (0.1, 0, 0), beside + Eigen::RowVector3d (0, 0.1, 0),
      beside + Eigen::RowVector3d (0, 0, 0.1), beside + Eigen::RowVector3d (1, 1, 1), beside + Eigen::RowVector3d (2, 1, 1);
  Faces faces (mesh.faceCount () + 4, 3);
  faces.topRows (mesh.faceCount ()) = mesh.faces ();
  faces.bottomRows (4) << n, n + 2, n + 1, n, n + 1, n + 3, n, n + 3, n + 2, n + 1, n + 2, n + 3;
  io::saveMesh (file.string (), TriangleMesh (vertices, faces));
  const auto run = estimate ("--input " + frames.string () + " --output " + (dir_ / "out").string () +
                             " --stop-after topology");
  ASSERT_EQ (run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse (io::readTextFile ((dir_ / "out" / "report.json").string ()));
  std::vector<std::string> frame_3;
  for (const auto& warning : report["warnings"])
    if (warning.get<std::string> ().rfind ("frame 3 ", 0) == 0)
      frame_3.push_back (warning.get<std::string> ());
  ASSERT_EQ (frame_3.size (), 3u) << report["warnings"].dump ();
  EXPECT_THAT (frame_3[0], HasSubstr ("frame_0003.ply"));
  EXPECT_THAT (frame_3[0], HasSubstr ("2 connected surfaces"));
  EXPECT_THAT (frame_3[1], HasSubstr ("2 vertices belong to no triangle"));
  // The tetrahedron, in one frame only, is a glitch of Step I: no interval of its own.
  EXPECT_THAT (frame_3[2], HasSubstr ("2 surfaces of genus 0, unlike the rest of its interval"));
  EXPECT_EQ (report["glitch_frames"], nlohmann::json::array ({3}));
  EXPECT_EQ (report["intervals"].size (), 1u);
}

// Noise along the normals (a depth camera's) is measured and smoothed before Step I; clean
// frames are measured clean and left as they are.
TEST_F (KinematicEstimate, NoisyFramesAreSmoothedBeforeStepIAndCleanOnesAreNot)
{
  const auto roughnessAndSteps = [this] (const std::string& extra) {
    fs::remove_all (dir_ / "frames");
    const fs::path frames = makeFrames (extra);
    const auto run = estimate ("--input " + frames.string () + " --output " + (dir_ / "out").string () +
                               " --stop-after topology");
    EXPECT_EQ (run.exit_code, 0) << run.err;
    return nlohmann::json::parse (io::readTextFile ((dir_ / "out" / "report.json").string ()))["denoise"];
  };
  const nlohmann::json clean = roughnessAndSteps ("");
  const nlohmann::json noisy = roughnessAndSteps ("--noise 0.004");
  ASSERT_EQ (clean["iterations"].size (), 8u);
  ASSERT_EQ (noisy["iterations"].size (), 8u);
  for (int f = 0; f < 8; ++f)
  {
    EXPECT_EQ (clean["iterations"][f], 0) << "frame " << f;
    EXPECT_LT (clean["input_roughness"][f].get<double> (), 0.06) << "frame " << f;
    EXPECT_GT (noisy["iterations"][f], 0) << "frame " << f;
    EXPECT_GT (noisy["input_roughness"][f].get<double> (), 0.1) << "frame " << f;
  }
}

TEST_F (KinematicEstimate, ConesStageWritesLabelledReferenceMeshesAndTheConeList)
{
  const fs::path frames = makeFrames ();
  const auto run = estimate ("--input " + frames.string () + " --output " + (dir_ / "out").string () + " --stop-after cones");
  ASSERT_EQ (run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse (io::readTextFile ((dir_ / "out" / "report.json").string ()));
  // theta_r = auto by default: the value the sweep chose, inside the swept range.
  EXPECT_TRUE (report["theta_r_automatic"].get<bool> ());
  EXPECT_GE (report["theta_r"].get<double> (), 1.0);
  EXPECT_LE (report["theta_r"].get<double> (), 2.0);
  ASSERT_EQ (report["cones"].size (), report["intervals"].size ());
  const auto& first = report["cones"][0];
  ASSERT_FALSE (first["cones"].empty ());  // a snake has two tips
  for (const auto& cone : first["cones"])
  {
    EXPECT_GT (cone["annulus_count"].get<int> (), 0);
    ASSERT_FALSE (cone["areas"].empty ());
    for (const auto& area : cone["areas"])
      EXPECT_TRUE (area["kind"] == "rigid" || area["kind"] == "non_rigid");
  }
  io::MeshAttributes attributes;
  const TriangleMesh labelled = io::loadMesh ((dir_ / "out" / "labels" / "interval_00.ply").string (), &attributes);
  ASSERT_EQ (static_cast<int> (attributes.labels.size ()), labelled.vertexCount ());
  EXPECT_TRUE (std::any_of (attributes.labels.begin (), attributes.labels.end (), [] (int l) { return l >= 0; }));
}

TEST_F (KinematicEstimate, WritesASkeletonWhoseBonesKeepOneLengthAndWhoseTipsAreTheBodysTips)
{
  // A human of 24 frames (seed 451, not used to choose any setting): the default run goes to
  // the end and writes skeleton.json, the measured joints, and every vertex labelled.
  const fs::path frames = dir_ / "human";
  const auto made = test::runApp ("kinematic_synth", "--preset human --frames 24 --seed 451 --resolution 80 --quiet --output " +
                                                         frames.string (), dir_);
  ASSERT_EQ (made.exit_code, 0) << made.err;
  const fs::path out = dir_ / "out";
  const auto run = estimate ("--input " + frames.string () + " --output " + out.string ());
  ASSERT_EQ (run.exit_code, 0) << run.err;
  const Skeleton estimate = io::readSkeleton ((out / "skeleton.json").string ());
  const Skeleton truth = io::readSkeleton ((frames / "ground_truth.json").string ());
  ASSERT_EQ (estimate.frameCount (), 24);
  EXPECT_EQ (io::readSkeleton ((out / "measured_skeleton.json").string ()).jointCount (), estimate.jointCount ());
  const double s = *truth.bbox_diagonal;
  // Every bone keeps one length in every frame.
  for (const SkeletonBone& bone : estimate.bones)
    for (int f = 0; f < estimate.frameCount (); ++f)
      EXPECT_NEAR ((*estimate.positions[f][bone.child] - *estimate.positions[f][bone.parent]).norm (), bone.length, 1e-6 * s);
  // Every leaf Step II tracked through the interval is a tip of the tree, at the end of a true
  // extremity (a human has five; Step II's tracking can lose one in fast motion, see
  // doc/kinematics.md). A foot's leaf may sit at the heel, 7% of s from the truth's tip joint
  // at the toes, where a track is bridged while the maximum of mu is at the toes.
  int tips = 0;
  for (int j = 0; j < estimate.jointCount (); ++j)
  {
    if (estimate.degree (j) != 1 || estimate.joints[j].name.rfind ("leaf_", 0) != 0)
      continue;
    ++tips;
    double nearest = std::numeric_limits<double>::infinity ();
    for (int g = 0; g < truth.jointCount (); ++g)
      if (truth.degree (g) == 1)
        nearest = std::min (nearest, (*estimate.positions[0][j] - *truth.positions[0][g]).norm ());
    EXPECT_LT (nearest, 0.08 * s) << estimate.joints[j].name;
  }
  const nlohmann::json report = nlohmann::json::parse (io::readTextFile ((out / "report.json").string ()));
  EXPECT_EQ (tips, report["alignment"]["intervals"][0]["leaf_count"].get<int> ());
  EXPECT_LE (tips, 5);
  EXPECT_EQ (report["skeleton"]["joints"].get<int> (), estimate.jointCount ());
  // The positions that were not measured are marked, as many as the report counts.
  ASSERT_EQ (estimate.inferred.size (), 24u);
  int inferred = 0;
  for (const std::vector<bool>& frame : estimate.inferred)
    inferred += static_cast<int> (std::count (frame.begin (), frame.end (), true));
  EXPECT_EQ (inferred, report["skeleton"]["inferred_positions"].get<int> ());
  EXPECT_TRUE (report["parameters"]["skeleton"]["split_areas"].get<bool> ());
  EXPECT_TRUE (report["timings"].contains ("kinematics"));
  // --constraint-weight auto (the default) tried every weight and kept the structure that the
  // fixed bone lengths fit best.
  EXPECT_TRUE (report["parameters"]["alignment"]["constraint_weight_automatic"].get<bool> ());
  const nlohmann::json& candidates = report["alignment"]["constraint_weight_candidates"];
  ASSERT_EQ (candidates.size (), 3u);
  const auto kept = std::min_element (candidates.begin (), candidates.end (), [] (const auto& a, const auto& b) {
    return a["bone_fit_rms"].template get<double> () < b["bone_fit_rms"].template get<double> ();
  });
  EXPECT_EQ (report["parameters"]["alignment"]["constraint_weight"], (*kept)["constraint_weight"]);
  EXPECT_EQ (report["skeleton"]["bone_fit_rms"], (*kept)["bone_fit_rms"]);
  io::MeshAttributes attributes;
  io::loadMesh ((out / "labels" / "interval_00.ply").string (), &attributes);
  EXPECT_TRUE (std::all_of (attributes.labels.begin (), attributes.labels.end (), [] (int l) { return l >= 0; }));
  // The same skeleton as an animation (tests/io/test_bvh_io.cpp checks its forward kinematics).
  const std::string bvh = io::readTextFile ((out / "skeleton.bvh").string ());
  EXPECT_EQ (bvh, io::formatBvh (estimate));
  EXPECT_THAT (bvh, HasSubstr ("Frames: 24\nFrame Time: 0.03333333333\n"));
  // And with the input's surface skinned to it (tests/io/test_gltf_io.cpp poses it).
  const nlohmann::json rig = nlohmann::json::parse (io::readTextFile ((out / "rig.gltf").string ()));
  EXPECT_EQ (rig["asset"]["version"], "2.0");
  const TriangleMesh first = io::loadMesh ((frames / "frame_0000.ply").string ());
  const nlohmann::json& position = rig["accessors"][rig["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int> ()];
  EXPECT_EQ (position["count"].get<int> (), first.vertexCount ());
  EXPECT_EQ (rig["animations"][0]["channels"].size (), rig["nodes"].size ());  // every joint and the root's position
}

TEST_F (KinematicEstimate, PointCloudsAreMeshedAndGiveTheSkeleton)
{
  // A human as a capture rig gives it: each frame a cloud of 20,000 points drawn anew on the
  // surface, without normals (seed 463, not used to choose any setting). The bars come from
  // seeds 501-507 of the same kind (doc/point_clouds.md): mean error 0.86-1.65%, recall at
  // least 12 of 14, precision at least 13 of 18.
  if (!fs::exists (test::appPath ("kinematic_eval")))
    GTEST_SKIP () << "kinematic_eval is not built";
  const fs::path clouds = dir_ / "clouds";
  const auto made = test::runApp ("kinematic_synth", "--preset human --frames 40 --seed 463 --point-cloud 20000 --quiet --output " +
                                                         clouds.string (), dir_);
  ASSERT_EQ (made.exit_code, 0) << made.err;
  ASSERT_TRUE (fs::exists (clouds / "frame_0039.pcd"));
  const fs::path out = dir_ / "out";
  const auto run = estimate ("--input " + clouds.string () + " --output " + out.string ());
  ASSERT_EQ (run.exit_code, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse (io::readTextFile ((out / "report.json").string ()));
  EXPECT_EQ (report["parameters"]["point_cloud_meshing"]["poisson_depth"], 7);
  for (const auto& count : report["vertex_counts"])  // one closed surface of about 10,000 vertices
    EXPECT_GT (count.get<int> (), 5000);
  EXPECT_EQ (report["topology_signatures"][0]["components"], 1);
  EXPECT_EQ (report["topology_signatures"][0]["genus"], 0);
  const auto scored = test::runApp ("kinematic_eval", "--json --estimate " + (out / "skeleton.json").string () +
                                                          " --truth " + (clouds / "ground_truth.json").string (),
                                    dir_);
  ASSERT_EQ (scored.exit_code, 0) << scored.err;
  const nlohmann::json score = nlohmann::json::parse (scored.out);
  EXPECT_LE (score["joint_error_mean"].get<double> (), 2.0);
  EXPECT_GE (score["recall"].get<double> (), 0.85);
  EXPECT_GE (score["precision"].get<double> (), 0.7);
  EXPECT_LT (score["bone_length_cv"].get<double> (), 0.1);
}

TEST_F (KinematicEstimate, StoppingBeforeTheSkeletonWritesNoSkeleton)
{
  const fs::path frames = makeFrames ();
  const auto run = estimate ("--input " + frames.string () + " --output " + (dir_ / "out").string () + " --stop-after alignment");
  ASSERT_EQ (run.exit_code, 0) << run.err;
  EXPECT_FALSE (fs::exists (dir_ / "out" / "skeleton.json"));
  EXPECT_TRUE (fs::exists (dir_ / "out" / "report.json"));
}

TEST_F (KinematicEstimate, AGivenConstraintWeightAlignsOnce)
{
  const fs::path frames = makeFrames ();
  const auto run = estimate ("--input " + frames.string () + " --output " + (dir_ / "out").string () +
                             " --constraint-weight 0.05 --fps 25");
  ASSERT_EQ (run.exit_code, 0) << run.err;
  EXPECT_THAT (io::readTextFile ((dir_ / "out" / "skeleton.bvh").string ()), HasSubstr ("Frame Time: 0.04\n"));
  const nlohmann::json report = nlohmann::json::parse (io::readTextFile ((dir_ / "out" / "report.json").string ()));
  EXPECT_DOUBLE_EQ (report["parameters"]["alignment"]["constraint_weight"].get<double> (), 0.05);
  EXPECT_FALSE (report["parameters"]["alignment"]["constraint_weight_automatic"].get<bool> ());
  EXPECT_FALSE (report["alignment"].contains ("constraint_weight_candidates"));
  EXPECT_TRUE (fs::exists (dir_ / "out" / "skeleton.json"));
}

TEST_F (KinematicEstimate, ARunRemovesTheResultsOfAnEarlierRun)
{
  const fs::path frames = makeFrames ();
  const fs::path out = dir_ / "out";
  ASSERT_EQ (estimate ("--input " + frames.string () + " --output " + out.string ()).exit_code, 0);
  ASSERT_TRUE (fs::exists (out / "aligned" / "frame_0000.ply"));
  ASSERT_TRUE (fs::exists (out / "labels" / "interval_00.ply"));
  const auto run = estimate ("--input " + frames.string () + " --output " + out.string () + " --stop-after topology");
  ASSERT_EQ (run.exit_code, 0) << run.err;
  EXPECT_TRUE (fs::exists (out / "report.json"));
  EXPECT_FALSE (fs::exists (out / "aligned" / "frame_0000.ply"));
  EXPECT_FALSE (fs::exists (out / "labels" / "interval_00.ply"));
  // A file where the output folder should be is refused before any work.
  const auto into_file = estimate ("--input " + frames.string () + " --output " + (out / "report.json").string ());
  EXPECT_EQ (into_file.exit_code, 2);
  EXPECT_THAT (into_file.err, HasSubstr ("not a folder"));
}

TEST_F (KinematicEstimate, AMissingInputIsOneLineAndExitCodeTwoAndNoReport)
{
  const auto run = estimate ("--input " + (dir_ / "nowhere").string () + " --output " + (dir_ / "out").string ());
  EXPECT_EQ (run.exit_code, 2);
  EXPECT_EQ (lineCount (run.err), 1) << run.err;
  EXPECT_THAT (run.err, HasSubstr ("nowhere"));
  EXPECT_FALSE (fs::exists (dir_ / "out")) << "a failed run leaves no folder it made";
}

TEST_F (KinematicEstimate, AFailedRunKeepsAnExistingFolderAndWhatTheUserPutInIt)
{
  const fs::path out = dir_ / "mine";
  fs::create_directories (out / "aligned");
  io::writeTextFile ((out / "notes.txt").string (), "keep me\n");
  io::writeTextFile ((out / "aligned" / "frame_0000.ply").string (), "an earlier run's frame\n");
  const auto run = estimate ("--input " + (dir_ / "nowhere").string () + " --output " + out.string ());
  EXPECT_EQ (run.exit_code, 2);
  EXPECT_TRUE (fs::exists (out / "notes.txt"));
  EXPECT_FALSE (fs::exists (out / "aligned"));
  EXPECT_FALSE (fs::exists (out / "report.json"));
}

TEST_F (KinematicEstimate, ABadFrameIsNamedWithItsFileAndFrame)
{
  const fs::path frames = makeFrames ();
  // Frame 5 gets a NaN coordinate.
  const fs::path bad = frames / "frame_0005.ply";
  TriangleMesh mesh = io::loadMesh (bad.string ());
  Vertices vertices = mesh.vertices ();
  vertices (3, 1) = std::nan ("");
  std::string text = "ply\nformat ascii 1.0\nelement vertex " + std::to_string (vertices.rows ()) +
                     "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                     std::to_string (mesh.faceCount ()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int v = 0; v < vertices.rows (); ++v)
    text += std::to_string (vertices (v, 0)) + " " + (v == 3 ? std::string ("nan") : std::to_string (vertices (v, 1))) +
            " " + std::to_string (vertices (v, 2)) + "\n";
  for (int f = 0; f < mesh.faceCount (); ++f)
    text += "3 " + std::to_string (mesh.faces () (f, 0)) + " " + std::to_string (mesh.faces () (f, 1)) + " " +
            std::to_string (mesh.faces () (f, 2)) + "\n";
  io::writeTextFile (bad.string (), text);

  const auto run = estimate ("--input " + frames.string () + " --output " + (dir_ / "out").string ());
  EXPECT_EQ (run.exit_code, 2);
  EXPECT_EQ (lineCount (run.err), 1) << run.err;
  EXPECT_THAT (run.err, HasSubstr ("frame_0005.ply"));
  EXPECT_THAT (run.err, HasSubstr ("frame 5"));
  EXPECT_THAT (run.err, HasSubstr ("vertex 3"));
  EXPECT_FALSE (fs::exists (dir_ / "out"));
}

TEST_F (KinematicEstimate, BadOptionsAreRejected)
{
  const fs::path frames = makeFrames ();
  for (const char* options : {"--mu sometimes", "--bins 1", "--threads -3", "--stop-after everything",
                              "--theta-r -1", "--theta-r often", "--split-areas maybe", "--constraint-weight 0",
                              "--constraint-weight nan", "--constraint-weight 0.05x", "--min-annulus-ratio 2",
                              "--denoise-iterations -1", "--denoise-roughness 0", "--fps 0",
                              "--no-such-option"})
  {
    const auto run = estimate ("--input " + frames.string () + " --output " + (dir_ / "out").string () + " " + options);
    EXPECT_EQ (run.exit_code, 2) << options;
    EXPECT_EQ (lineCount (run.err), 1) << options << ": " << run.err;
  }
  EXPECT_FALSE (fs::exists (dir_ / "out" / "report.json"));
  EXPECT_EQ (estimate ("--help").exit_code, 0);
}

TEST_F (KinematicEstimate, EveryProgramTellsItsVersion)
{
  for (const char* program : {"kinematic_estimate", "kinematic_eval", "kinematic_synth", "kinematic_rig"})
  {
    const auto run = test::runApp (program, "--version", dir_);
    EXPECT_EQ (run.exit_code, 0) << program;
    EXPECT_THAT (run.out, testing::ContainsRegex (std::string ("^") + program + " \\(pcl_kinematics\\) [0-9]+\\.[0-9]+\\.[0-9]+"))
        << program;
  }
}

// A short real capture (10 frames of a time-varying human) whose joints bend only a few
// degrees: the run still goes to the end, with the five extremities as tips, and says that its
// joints could not be told from noise by their bend.
TEST_F (KinematicEstimate, ShortRealCaptureRunsToTheEndWithFiveTips)
{
  PCL_KINEMATICS_REQUIRE_DATA ("tvmc/mitch");
  const fs::path out = dir_ / "mitch";
  const auto run = estimate ("--input " + data_dir.string () + " --output " + out.string ());
  ASSERT_EQ (run.exit_code, 0) << run.err;
  const Skeleton skeleton = io::readSkeleton ((out / "skeleton.json").string ());
  // The five extremities are tips: joints named after their leaf, with a parent and no child
  // (a root with one child, as rigs often have, is no tip). The tree may also end in a joint
  // that no leaf continues (doc/kinematics.md, "Real captures").
  int tips = 0;
  for (int j = 0; j < skeleton.jointCount (); ++j)
    tips += skeleton.joints[j].name.rfind ("leaf_", 0) == 0 && skeleton.joints[j].parent >= 0 &&
                    skeleton.children (j).empty ()
                ? 1
                : 0;
  EXPECT_EQ (tips, 5);
  EXPECT_GT (skeleton.jointCount (), tips);

  // Where nothing bends, a cut cannot be told from a joint by its bend: the straight-joint test
  // removes nothing, as the stiff-joint test does (setMinimumArticulation).
  const fs::path unfiltered = dir_ / "mitch_all";
  ASSERT_EQ (estimate ("--input " + data_dir.string () + " --output " + unfiltered.string () + " --min-articulation 0")
                 .exit_code,
             0);
  EXPECT_EQ (io::readSkeleton ((unfiltered / "skeleton.json").string ()).jointCount (), skeleton.jointCount ());
}

// The rigged cow of ../shared/data: its poses bend one joint each, so each joint bends in one
// frame of eight. Its frames share one connectivity, so the motions are exact and such a joint
// must not be dropped as stiff (setMinimumBend) or straight (setMinimumArticulation): both
// hocks are found. A regression floor on real ground truth, below the figures measured
// (doc/kinematics.md: error 1.66%, recall 5/7).
TEST_F (KinematicEstimate, RiggedCowKeepsTheJointsThatBendInOnePoseOnly)
{
  PCL_KINEMATICS_REQUIRE_DATA ("cow-all");
  for (const char* program : {"kinematic_rig", "kinematic_eval"})
    if (!fs::exists (test::appPath (program)))
      GTEST_SKIP () << program << " is not built";
  const fs::path cow = dir_ / "cow";
  const auto made = test::runApp ("kinematic_rig", "--quiet --skeleton " + (data_dir / "cow.tgf").string () +
                                                       " --rest " + (data_dir / "cow.obj").string () + " --poses " +
                                                       (data_dir / "poses-2").string () + " --output " + cow.string (),
                                  dir_);
  ASSERT_EQ (made.exit_code, 0) << made.err;
  const fs::path out = dir_ / "cow.out";
  const auto run = estimate ("--input " + cow.string () + " --output " + out.string ());
  ASSERT_EQ (run.exit_code, 0) << run.err;
  const auto scored = test::runApp ("kinematic_eval", "--json --estimate " + (out / "skeleton.json").string () +
                                                          " --truth " + (cow / "ground_truth.json").string (),
                                    dir_);
  ASSERT_EQ (scored.exit_code, 0) << scored.err;
  const nlohmann::json figures = nlohmann::json::parse (scored.out);
  EXPECT_GE (figures["recall"].get<double> (), 0.5);
  EXPECT_LE (figures["joint_error_mean"].get<double> (), 2.5);

  // The hocks (TGF joints 11 and 13) are each within 2% of the diagonal of an estimated joint
  // in every frame on average.
  const Skeleton truth = io::readSkeleton ((cow / "ground_truth.json").string ());
  const Skeleton estimated = io::readSkeleton ((out / "skeleton.json").string ());
  for (int hock : {10, 12})
  {
    double nearest = std::numeric_limits<double>::infinity ();
    for (int j = 0; j < estimated.jointCount (); ++j)
    {
      double sum = 0.0;
      int known = 0;
      for (int f = 0; f < truth.frameCount (); ++f)
        if (estimated.positions[f][j])
        {
          sum += (*estimated.positions[f][j] - *truth.positions[f][hock]).norm ();
          ++known;
        }
      if (known > 0)
        nearest = std::min (nearest, sum / known);
    }
    EXPECT_LT (nearest, 0.02 * *truth.bbox_diagonal) << truth.joints[hock].name;
  }
}
