#include "render_test_utils.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/visualization/scene_renderer.h>
#include <test_data.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace kin = pcl::kinematics;
namespace viz = pcl::kinematics::visualization;
namespace fs = std::filesystem;
using kin::test::colourDistance;
using kin::test::makeSphere;
using kin::test::readPng;

namespace {

const std::array<int, 3> kWhite = {255, 255, 255};

/** Sets DISPLAY for the lifetime of the object, then puts the old value back. */
class ScopedDisplay
{
public:
  explicit ScopedDisplay (const char* value)
  {
    if (const char* old = std::getenv ("DISPLAY"))
      old_ = old;
    ::setenv ("DISPLAY", value, 1);
  }
  ~ScopedDisplay ()
  {
    if (old_)
      ::setenv ("DISPLAY", old_->c_str (), 1);
    else
      ::unsetenv ("DISPLAY");
  }
  ScopedDisplay (const ScopedDisplay&) = delete;
  ScopedDisplay&
  operator= (const ScopedDisplay&) = delete;

private:
  std::optional<std::string> old_;
};

}  // namespace

TEST (LabelColor, UndefinedIsGreyAndLabelsAreDistinct)
{
  EXPECT_TRUE (viz::SceneRenderer::labelColor (-1).isApprox (Eigen::Vector3d (0.6, 0.6, 0.6)));
  EXPECT_TRUE (viz::SceneRenderer::labelColor (-7).isApprox (Eigen::Vector3d (0.6, 0.6, 0.6)));
  const Eigen::Vector3d grey (0.6, 0.6, 0.6);
  auto distance = [] (int a, int b) {
    return (viz::SceneRenderer::labelColor (a) - viz::SceneRenderer::labelColor (b)).norm ();
  };
  for (int a = 0; a < 300; ++a)
  {
    const Eigen::Vector3d ca = viz::SceneRenderer::labelColor (a);
    EXPECT_TRUE ((ca.array () >= 0.0).all () && (ca.array () <= 1.0).all ()) << a;
    EXPECT_GT ((ca - grey).norm (), 0.3) << "label " << a << " looks undefined";
    // Consecutive labels are often neighbouring parts.
    EXPECT_GT (distance (a, a + 1), 0.3) << a;
  }
  for (int a = 0; a < 64; ++a)
    for (int b = a + 1; b < 64; ++b)
      EXPECT_GT (distance (a, b), a < 20 && b < 20 ? 0.15 : 0.02) << a << " vs " << b;
}

TEST (SceneRenderer, RejectsBadInput)
{
  viz::SceneRenderer renderer;
  const kin::TriangleMesh sphere = makeSphere (Eigen::Vector3d::Zero (), 1.0);
  const kin::TriangleMesh points (sphere.vertices (), kin::Faces (0, 3));
  EXPECT_THROW (renderer.addMesh (points, Eigen::Vector3d (1, 0, 0)), kin::KinematicsException);
  EXPECT_THROW (renderer.addMesh (sphere, Eigen::Vector3d (1.5, 0, 0)), kin::KinematicsException);
  EXPECT_THROW (renderer.addMesh (sphere, Eigen::Vector3d (1, 0, 0), 0.0), kin::KinematicsException);
  const viz::VertexColors too_few = viz::VertexColors::Zero (3, 3);
  EXPECT_THROW (renderer.addMesh (sphere, too_few), kin::KinematicsException);
  EXPECT_THROW (renderer.addLabeledMesh (sphere, std::vector<int> (5, 0)), kin::KinematicsException);
  const std::vector<kin::Skeleton::Position> joints = {Eigen::Vector3d::Zero (), Eigen::Vector3d::UnitX ()};
  EXPECT_THROW (renderer.addSkeleton (joints, {{0, 2, 1.0}}), kin::KinematicsException);
  kin::Skeleton skeleton;
  skeleton.positions = {joints};
  EXPECT_THROW (renderer.addSkeleton (skeleton, 1), kin::KinematicsException);
  EXPECT_THROW (renderer.setCamera (Eigen::Vector3d (0, 1, 0), Eigen::Vector3d (0, 2, 0)),
                kin::KinematicsException);
  EXPECT_THROW (renderer.setCamera (Eigen::Vector3d::Zero (), Eigen::Vector3d (0, 1, 0)),
                kin::KinematicsException);
  EXPECT_THROW (renderer.setZoom (0.0), kin::KinematicsException);
  EXPECT_EQ (renderer.meshCount (), 0);
  EXPECT_EQ (renderer.skeletonCount (), 0);

  const fs::path dir = kin::test::makeTempDir ("viz_bad_input");
  const fs::path png = dir / "empty.png";
  EXPECT_THROW (renderer.renderToPng (png.string (), 64, 64), kin::KinematicsException);
  renderer.addMesh (sphere, Eigen::Vector3d (1, 0, 0));
  EXPECT_THROW (renderer.renderToPng (png.string (), 8, 64), kin::KinematicsException);
  EXPECT_THROW (renderer.renderToPng ((dir / "missing" / "x.png").string (), 64, 64),
                kin::KinematicsException);
  EXPECT_FALSE (fs::exists (png));
  fs::remove_all (dir);
}

TEST (SceneRenderer, WithoutDisplayThrowsAndWritesNothing)
{
  const ScopedDisplay no_display ("");
  std::string reason;
  if (viz::SceneRenderer::isRenderingAvailable (&reason))
    GTEST_SKIP () << "this VTK build renders without an X display";
  EXPECT_NE (reason.find ("DISPLAY"), std::string::npos) << reason;
  viz::SceneRenderer renderer;
  renderer.addMesh (makeSphere (Eigen::Vector3d::Zero (), 1.0), Eigen::Vector3d (1, 0, 0));
  const fs::path dir = kin::test::makeTempDir ("viz_no_display");
  const fs::path png = dir / "sphere.png";
  EXPECT_THROW (renderer.renderToPng (png.string (), 64, 64), kin::KinematicsException);
  EXPECT_TRUE (fs::is_empty (dir));
  fs::remove_all (dir);
}

TEST (SceneRenderer, SphereFillsTheCentreNotTheCorner)
{
  PCL_KINEMATICS_REQUIRE_RENDERING ();
  viz::SceneRenderer renderer;
  renderer.addMesh (makeSphere (Eigen::Vector3d (3, -2, 5), 0.7), Eigen::Vector3d (0.2, 0.4, 0.9));
  const fs::path dir = kin::test::makeTempDir ("viz_sphere");
  const fs::path png = dir / "sphere.png";
  renderer.renderToPng (png.string (), 200, 120);
  const kin::test::Picture picture = readPng (png.string ());
  ASSERT_EQ (picture.width, 200);
  ASSERT_EQ (picture.height, 120);
  EXPECT_EQ (picture.at (0, 0), kWhite);
  EXPECT_EQ (picture.at (199, 119), kWhite);
  EXPECT_GT (colourDistance (picture.centre (), kWhite), 60);
  // Blue dominates the lit front of a blue sphere.
  EXPECT_GT (picture.centre ()[2], picture.centre ()[0] + 40);
  // Nothing else is left in the folder (the temporary file was renamed).
  EXPECT_EQ (std::distance (fs::directory_iterator (dir), fs::directory_iterator ()), 1);
  fs::remove_all (dir);
}

TEST (SceneRenderer, LabelsGiveDifferentColours)
{
  PCL_KINEMATICS_REQUIRE_RENDERING ();
  const kin::TriangleMesh left = makeSphere (Eigen::Vector3d (-1.2, 0, 0), 1.0);
  const kin::TriangleMesh right = makeSphere (Eigen::Vector3d (1.2, 0, 0), 1.0);
  const kin::TriangleMesh both = kin::test::concatenate (left, right);
  std::vector<int> labels (static_cast<std::size_t> (both.vertexCount ()), 0);
  std::fill (labels.begin () + left.vertexCount (), labels.end (), 1);

  viz::SceneRenderer renderer;
  renderer.setBackgroundColor (Eigen::Vector3d (0, 0, 0));
  renderer.addLabeledMesh (both, labels);
  const fs::path dir = kin::test::makeTempDir ("viz_labels");
  const fs::path png = dir / "labels.png";
  renderer.renderToPng (png.string (), 240, 120);
  const kin::test::Picture picture = readPng (png.string ());
  ASSERT_EQ (picture.width, 240);
  // The spheres span the lit part of the middle row; their centres lie a quarter of that span
  // in from either end.
  const std::array<int, 3> black = {0, 0, 0};
  int first = -1;
  int last = -1;
  for (int x = 0; x < picture.width; ++x)
    if (colourDistance (picture.at (x, 60), black) > 0)
    {
      first = first < 0 ? x : first;
      last = x;
    }
  ASSERT_GE (first, 0) << "nothing was drawn";
  const std::array<int, 3> a = picture.at (first + (last - first) / 4, 60);
  const std::array<int, 3> b = picture.at (last - (last - first) / 4, 60);
  EXPECT_GT (colourDistance (a, black), 60);
  EXPECT_GT (colourDistance (b, black), 60);
  EXPECT_GT (colourDistance (a, b), 60) << "labels 0 and 1 rendered alike";
  EXPECT_EQ (picture.at (0, 0), black);
  fs::remove_all (dir);
}

TEST (SceneRenderer, TransparentMeshShowsWhatIsBehind)
{
  PCL_KINEMATICS_REQUIRE_RENDERING ();
  const fs::path dir = kin::test::makeTempDir ("viz_transparent");
  const fs::path png = dir / "over.png";
  viz::SceneRenderer renderer;
  renderer.addMesh (makeSphere (Eigen::Vector3d::Zero (), 1.0), Eigen::Vector3d (1, 0, 0));
  // A larger blue sphere in front of it, half transparent: the centre mixes blue and red.
  renderer.addMesh (makeSphere (Eigen::Vector3d::Zero (), 1.3), Eigen::Vector3d (0, 0, 1), 0.5);
  renderer.renderToPng (png.string (), 128, 128);
  const std::array<int, 3> mixed = readPng (png.string ()).centre ();
  EXPECT_GT (mixed[0], 40) << "the red sphere behind is hidden";
  EXPECT_GT (mixed[2], 40) << "the blue sphere in front is missing";
  fs::remove_all (dir);
}

TEST (SceneRenderer, SkeletonAloneIsDrawn)
{
  PCL_KINEMATICS_REQUIRE_RENDERING ();
  const fs::path dir = kin::test::makeTempDir ("viz_skeleton");
  const fs::path png = dir / "skeleton.png";
  kin::Skeleton skeleton;
  skeleton.joints = {{0, "root", -1}, {1, "tip", 0}, {2, "hidden", 1}};
  skeleton.bones = {{0, 1, 2.0}, {1, 2, 1.0}};
  skeleton.positions = {{Eigen::Vector3d (-1, 0, 0), Eigen::Vector3d (1, 0, 0), std::nullopt}};
  viz::SceneRenderer renderer;
  viz::SkeletonStyle style;
  style.joint_radius = 0.2;
  style.bone_radius = 0.1;
  renderer.addSkeleton (skeleton, 0, style);
  renderer.renderToPng (png.string (), 160, 80);
  const kin::test::Picture picture = readPng (png.string ());
  // The bone runs through the centre; the corners stay background.
  EXPECT_GT (colourDistance (picture.centre (), kWhite), 40);
  EXPECT_EQ (picture.at (0, 0), kWhite);
  EXPECT_EQ (picture.at (0, 79), kWhite);
  fs::remove_all (dir);
}
