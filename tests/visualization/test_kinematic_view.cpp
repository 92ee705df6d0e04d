// kinematic_view end to end: the program as a user runs it.

#include "render_test_utils.h"

#include <app_runner.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/skeleton_io.h>
#include <test_data.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace kin = pcl::kinematics;
namespace fs = std::filesystem;

namespace {

/** A folder with a labelled two-sphere PLY, an unlabelled OBJ and a one-frame skeleton. */
class KinematicView : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    dir_ = kin::test::makeTempDir ("kinematic_view");
    const kin::TriangleMesh left = kin::test::makeSphere (Eigen::Vector3d (-1.2, 0, 0), 1.0);
    const kin::TriangleMesh both =
        kin::test::concatenate (left, kin::test::makeSphere (Eigen::Vector3d (1.2, 0, 0), 1.0));
    kin::io::MeshAttributes attributes;
    attributes.labels.assign (static_cast<std::size_t> (both.vertexCount ()), 3);
    std::fill (attributes.labels.begin (), attributes.labels.begin () + left.vertexCount (), -1);
    kin::io::saveMesh (path ("labelled.ply"), both, attributes);
    kin::io::saveMesh (path ("plain.obj"), left);

    kin::Skeleton skeleton;
    skeleton.joints = {{0, "root", -1}, {1, "tip", 0}};
    skeleton.bones = {{0, 1, 2.4}};
    skeleton.positions = {{Eigen::Vector3d (-1.2, 0, 0), Eigen::Vector3d (1.2, 0, 0)}};
    skeleton.intervals = {{0, 0}};
    kin::io::writeSkeleton (path ("skeleton.json"), skeleton);
  }

  void
  TearDown () override
  {
    fs::remove_all (dir_);
  }

  std::string
  path (const std::string& name) const
  {
    return (dir_ / name).string ();
  }

  kin::test::AppOutcome
  run (const std::string& arguments) const
  {
    return kin::test::runApp ("kinematic_view", arguments, dir_);
  }

  /** Expects exit code 2, one line on stderr containing \a reason, and no \a png written. */
  void
  expectRejected (const std::string& arguments, const std::string& reason, const std::string& png)
  {
    const kin::test::AppOutcome outcome = run (arguments);
    EXPECT_EQ (outcome.exit_code, 2) << arguments << "\n" << outcome.err;
    EXPECT_NE (outcome.err.find (reason), std::string::npos) << outcome.err;
    EXPECT_EQ (std::count (outcome.err.begin (), outcome.err.end (), '\n'), 1) << outcome.err;
    EXPECT_FALSE (fs::exists (png)) << arguments;
  }

  fs::path dir_;
};

}  // namespace

TEST_F (KinematicView, BadInputExitsTwoAndWritesNothing)
{
  const std::string png = path ("out.png");
  expectRejected ("--mesh " + path ("missing.ply") + " --output " + png, "missing.ply", png);
  expectRejected ("--mesh " + path ("plain.obj") + " --labels --output " + png, "label", png);
  expectRejected ("--mesh " + path ("plain.obj") + " --size 800 --output " + png, "--size", png);
  expectRejected ("--mesh " + path ("plain.obj") + " --size 4x4 --output " + png, "size", png);
  expectRejected ("--mesh " + path ("plain.obj") + " --frame 0 --output " + png, "--skeleton", png);
  expectRejected ("--mesh " + path ("plain.obj") + " --skeleton " + path ("skeleton.json") +
                      " --frame 5 --output " + png,
                  "frame 5", png);
  expectRejected ("--mesh " + path ("plain.obj") + " --output " + path ("out.jpg"), ".png", path ("out.jpg"));
  expectRejected ("--mesh " + path ("plain.obj") + " --view 0,1,0 --up 0,2,0 --output " + png, "parallel", png);
  expectRejected ("--mesh " + path ("plain.obj") + " --output " + path ("no/such/folder/out.png"),
                  "does not exist", path ("no/such/folder/out.png"));
}

TEST_F (KinematicView, RendersLabelsOverlayAndSkeleton)
{
  PCL_KINEMATICS_REQUIRE_RENDERING ();
  const std::string png = path ("view.png");
  const kin::test::AppOutcome outcome =
      run ("--mesh " + path ("labelled.ply") + " --labels --over " + path ("plain.obj") + " --skeleton " +
           path ("skeleton.json") + " --frame 0 --opacity 0.6 --size 320x160 --output " + png);
  ASSERT_EQ (outcome.exit_code, 0) << outcome.err;
  EXPECT_TRUE (outcome.err.empty ()) << outcome.err;
  const kin::test::Picture picture = kin::test::readPng (png);
  EXPECT_EQ (picture.width, 320);
  EXPECT_EQ (picture.height, 160);
  const std::array<int, 3> white = {255, 255, 255};
  EXPECT_EQ (picture.at (0, 0), white);
  // The bone runs along the middle row between the sphere centres: never background there.
  EXPECT_GT (kin::test::colourDistance (picture.centre (), white), 40);
}
