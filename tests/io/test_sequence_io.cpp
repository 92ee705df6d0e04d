// Sequences: listing (directory, glob, single file), frame order, loading, saving, progress,
// errors, and the shared real captures when they are on this machine.

#include "io_test_utils.h"
#include "test_data.h"

#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

using namespace pcl::kinematics;
using namespace pcl::kinematics::test;

namespace {

class SequenceIo : public TempFolderTest
{
protected:
  /** A small valid mesh file named \a name in the test folder. */
  void
  touchMesh (const std::string& name) const
  {
    io::saveMesh (path (name), synthetic::makeIcosphere (1.0, 0));
  }

  std::vector<std::string>
  names (const std::vector<std::string>& files) const
  {
    std::vector<std::string> result;
    for (const std::string& file : files)
      result.push_back (std::filesystem::path (file).filename ().string ());
    return result;
  }
};

/** \a count frames of one sphere, each moved and scaled differently (shared connectivity). */
MeshSequence
makeMovingSphere (int count)
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 2);
  MeshSequence sequence;
  for (int f = 0; f < count; ++f)
  {
    Vertices moved = sphere.vertices () * (1.0 + 0.1 * f);
    moved.col (1).array () += 0.37 * f;
    sequence.addFrame (sphere.withVertices (moved));
  }
  return sequence;
}

}  // namespace

TEST_F (SequenceIo, FramesAreOrderedByTheLastNumberInTheName)
{
  for (const char* name : {"10.obj", "7.obj", "frame_0002.obj", "b.obj", "a.obj", "scan3_v12.obj", "0100.obj"})
    touchMesh (name);
  writeBytes (path ("notes.txt"), "not a mesh");
  writeBytes (path (".hidden.obj"), "v 0 0 0\n");
  EXPECT_EQ (names (io::listSequenceFiles (dir_.string ())),
             (std::vector<std::string>{"frame_0002.obj", "7.obj", "10.obj", "scan3_v12.obj", "0100.obj", "a.obj",
                                       "b.obj"}));
}

TEST_F (SequenceIo, NumbersLongerThanAnIntegerStillOrder)
{
  for (const char* name : {"f99999999999999999999.ply", "f100000000000000000000.ply", "f5.ply"})
    touchMesh (name);
  EXPECT_EQ (names (io::listSequenceFiles (dir_.string ())),
             (std::vector<std::string>{"f5.ply", "f99999999999999999999.ply", "f100000000000000000000.ply"}));
}

TEST_F (SequenceIo, GlobSelectsAndOrdersItsMatches)
{
  for (const char* name : {"frame_11.ply", "frame_9.ply", "frame_10.ply", "other_1.ply", "frame_12.obj"})
    touchMesh (name);
  EXPECT_EQ (names (io::listSequenceFiles (path ("frame_*.ply"))),
             (std::vector<std::string>{"frame_9.ply", "frame_10.ply", "frame_11.ply"}));
  EXPECT_EQ (names (io::listSequenceFiles (path ("frame_1?.*"))),
             (std::vector<std::string>{"frame_10.ply", "frame_11.ply", "frame_12.obj"}));
  EXPECT_EQ (io::loadMeshSequence (path ("*_1[01].ply")).size (), 2);
}

TEST_F (SequenceIo, ASingleFileIsASequenceOfOneFrame)
{
  touchMesh ("only.off");
  EXPECT_EQ (io::listSequenceFiles (path ("only.off")), std::vector<std::string>{path ("only.off")});
  const MeshSequence sequence = io::loadMeshSequence (path ("only.off"));
  ASSERT_EQ (sequence.size (), 1);
  EXPECT_EQ (sequence[0].vertexCount (), 12);
  EXPECT_EQ (sequence.source (0), path ("only.off"));
}

TEST_F (SequenceIo, ListingErrorsNameThePath)
{
  const std::string missing = path ("missing");
  EXPECT_TRUE (throwsWith ([&] { io::listSequenceFiles (missing); }, {missing, "does not exist"}));
  EXPECT_TRUE (throwsWith ([&] { io::loadMeshSequence (dir_.string ()); }, {dir_.string (), "contains no mesh files"}));
  const std::string pattern = path ("*.ply");
  EXPECT_TRUE (throwsWith ([&] { io::loadMeshSequence (pattern); }, {pattern, "no file matches"}));
  writeBytes (path ("a.txt"), "text");
  const std::string text_pattern = path ("*.txt");
  EXPECT_TRUE (throwsWith ([&] { io::loadMeshSequence (text_pattern); }, {text_pattern, "none is a mesh file"}));
  EXPECT_TRUE (throwsWith ([&] { io::loadMeshSequence (std::vector<std::string>{}); }, {"no frame files"}));
  EXPECT_TRUE (throwsWith ([&] { io::listSequenceFiles (""); }, {"empty"}));
}

TEST_F (SequenceIo, SaveThenLoadSharesConnectivityAndKeepsPositions)
{
  const MeshSequence written = makeMovingSphere (6);
  io::saveMeshSequence (path ("out"), written);
  for (int f = 0; f < 6; ++f)
    EXPECT_TRUE (std::filesystem::exists (path ("out/frame_000" + std::to_string (f) + ".ply")));
  const MeshSequence read = io::loadMeshSequence (path ("out"));
  ASSERT_EQ (read.size (), 6);
  EXPECT_TRUE (read.sharesConnectivity ());
  for (int f = 0; f < 6; ++f)
  {
    expectSameMesh (written[f], read[f]);
    EXPECT_EQ (read[f].topologyPtr (), read[0].topologyPtr ()) << "frame " << f;
    EXPECT_EQ (std::filesystem::path (read.source (f)).filename (), "frame_000" + std::to_string (f) + ".ply");
  }
}

TEST_F (SequenceIo, SaveWithPrefixAndExtension)
{
  io::saveMeshSequence (path ("objs"), makeMovingSphere (3), "mesh_", ".obj");
  EXPECT_EQ (names (io::listSequenceFiles (path ("objs"))),
             (std::vector<std::string>{"mesh_0000.obj", "mesh_0001.obj", "mesh_0002.obj"}));
  EXPECT_TRUE (throwsWith ([&] { io::saveMeshSequence (path ("bad"), makeMovingSphere (1), "f", "xyz"); },
                           {"cannot write the mesh format 'xyz'"}));
}

TEST_F (SequenceIo, FramesWithDifferentConnectivityKeepTheirOwn)
{
  MeshSequence written;
  for (int f = 0; f < 5; ++f)
    written.addFrame (synthetic::makeIcosphere (1.0, f % 2 == 0 ? 1 : 2));
  io::saveMeshSequence (dir_.string (), written);
  const MeshSequence read = io::loadMeshSequence (dir_.string ());
  ASSERT_EQ (read.size (), 5);
  EXPECT_FALSE (read.sharesConnectivity ());
  for (int f = 0; f < 5; ++f)
    expectSameMesh (written[f], read[f]);
}

TEST_F (SequenceIo, ProgressIsReportedAsStageLoad)
{
  io::saveMeshSequence (dir_.string (), makeMovingSphere (9));
  std::vector<Progress> reports;
  io::loadMeshSequence (dir_.string (), [&] (const Progress& progress) { reports.push_back (progress); });
  ASSERT_GE (reports.size (), 2u);
  EXPECT_EQ (reports.front ().done, 0u);
  EXPECT_EQ (reports.back ().done, 9u);
  for (std::size_t i = 0; i < reports.size (); ++i)
  {
    EXPECT_EQ (reports[i].stage, "load");
    EXPECT_EQ (reports[i].total, 9u);
    if (i > 0)
    {
      EXPECT_GT (reports[i].done, reports[i - 1].done);
    }
  }
}

TEST_F (SequenceIo, TheFirstBadFrameIsNamedWithItsFileAndIndex)
{
  io::saveMeshSequence (dir_.string (), makeMovingSphere (12));
  writeBytes (path ("frame_0005.ply"), "");
  writeBytes (path ("frame_0009.ply"), "ply\ngarbage");
  for (int attempt = 0; attempt < 5; ++attempt)  // the threads race; the answer must not
  {
    try
    {
      io::loadMeshSequence (dir_.string ());
      ADD_FAILURE () << "a sequence with an empty frame loaded";
    }
    catch (const KinematicsException& error)
    {
      EXPECT_EQ (error.frame (), 5);
      EXPECT_EQ (error.file (), path ("frame_0005.ply"));
      EXPECT_NE (std::string (error.what ()).find ("frame 5: the file is empty"), std::string::npos)
          << error.what ();
    }
  }
  writeBytes (path ("frame_0000.ply"), "not a mesh");
  EXPECT_TRUE (throwsWith ([&] { io::loadMeshSequence (dir_.string ()); },
                           {path ("frame_0000.ply"), "frame 0", "not a PLY file"}));
}

TEST_F (SequenceIo, AThrowingProgressCallbackStopsTheLoad)
{
  io::saveMeshSequence (dir_.string (), makeMovingSphere (20));
  struct Cancelled : std::runtime_error
  {
    Cancelled () : std::runtime_error ("cancelled") {}
  };
  EXPECT_THROW (io::loadMeshSequence (dir_.string (),
                                      [] (const Progress& progress) {
                                        if (progress.done >= 3)
                                          throw Cancelled ();
                                      }),
                Cancelled);
}

TEST_F (SequenceIo, AnExplicitFileListKeepsItsOrder)
{
  io::saveMeshSequence (dir_.string (), makeMovingSphere (3));
  const std::vector<std::string> files = {path ("frame_0002.ply"), path ("frame_0000.ply")};
  const MeshSequence sequence = io::loadMeshSequence (files);
  ASSERT_EQ (sequence.size (), 2);
  EXPECT_EQ (sequence.source (0), files[0]);
  EXPECT_GT (sequence[0].boundingBoxDiagonal (), sequence[1].boundingBoxDiagonal ());
}

TEST (SequenceData, CraneHas175FramesOfSharedConnectivity)
{
  PCL_KINEMATICS_REQUIRE_DATA ("crane");
  const MeshSequence crane = io::loadMeshSequence (data_dir.string ());
  ASSERT_EQ (crane.size (), 175);
  EXPECT_TRUE (crane.sharesConnectivity ());
  for (int f = 0; f < crane.size (); ++f)
  {
    EXPECT_EQ (crane[f].vertexCount (), 10002) << "frame " << f;
    EXPECT_EQ (crane[f].faceCount (), 20000) << "frame " << f;
  }
  EXPECT_EQ (std::filesystem::path (crane.source (0)).filename (), "mesh_0000.obj");
  EXPECT_EQ (std::filesystem::path (crane.source (174)).filename (), "mesh_0174.obj");
  // The man walks: the frames are not all the same.
  EXPECT_GT ((crane[0].vertices () - crane[100].vertices ()).norm (), 0.0);
}

TEST (SequenceData, TvmcFramesDifferInVertexCount)
{
  PCL_KINEMATICS_REQUIRE_DATA ("tvmc/mitch");
  const MeshSequence mitch = io::loadMeshSequence (data_dir.string ());
  ASSERT_EQ (mitch.size (), 10);
  EXPECT_FALSE (mitch.sharesConnectivity ());
  std::set<int> counts;
  for (const TriangleMesh& frame : mitch.frames ())
  {
    counts.insert (frame.vertexCount ());
    EXPECT_GT (frame.vertexCount (), 10000);
  }
  EXPECT_GT (counts.size (), 1u);
}

TEST (SequenceData, HorseGallopOrdersItsZeroPaddedFrames)
{
  PCL_KINEMATICS_REQUIRE_DATA ("horse-gallop");
  const std::vector<std::string> files = io::listSequenceFiles ((data_dir / "*.obj").string ());
  ASSERT_EQ (files.size (), 48u);
  for (std::size_t f = 0; f < files.size (); ++f)
  {
    char expected[16];
    std::snprintf (expected, sizeof (expected), "%04d.obj", static_cast<int> (f + 1));
    EXPECT_EQ (std::filesystem::path (files[f]).filename (), expected);
  }
  const MeshSequence horse = io::loadMeshSequence (files);
  EXPECT_TRUE (horse.sharesConnectivity ());
  EXPECT_EQ (horse[0].vertexCount (), 8431);
  EXPECT_EQ (horse[47].faceCount (), 16843);
}
