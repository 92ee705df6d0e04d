// Round trips and hand-written files of every mesh format.

#include "io_test_utils.h"
#include "test_data.h"

#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl::kinematics;
using namespace pcl::kinematics::test;

namespace {

class MeshFormatTest : public TempFolderTest
{
};

// A sphere moved off the origin so that coordinates are not symmetric round numbers.
TriangleMesh
makeTestSphere ()
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.3, 2);
  Vertices moved = sphere.vertices ();
  moved.col (0).array () += 0.123456789;
  moved.col (2).array () -= 7.5;
  return sphere.withVertices (moved);
}

io::MeshAttributes
makeAttributes (int vertex_count)
{
  io::MeshAttributes attributes;
  for (int v = 0; v < vertex_count; ++v)
  {
    attributes.labels.push_back (v % 7 == 0 ? -v : v * 1000);
    attributes.colors.push_back ({static_cast<unsigned char> (v % 256), static_cast<unsigned char> ((v * 3) % 256),
                                  static_cast<unsigned char> (255 - v % 256)});
  }
  return attributes;
}

}  // namespace

using PlyIo = MeshFormatTest;
using ObjIo = MeshFormatTest;
using OffIo = MeshFormatTest;
using StlIo = MeshFormatTest;
using IoFormats = MeshFormatTest;

TEST_F (PlyIo, BinaryRoundTripIsExact)
{
  const TriangleMesh mesh = makeTestSphere ();
  io::saveMesh (path ("sphere.ply"), mesh);
  EXPECT_EQ (readBytes (path ("sphere.ply")).rfind ("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  io::MeshAttributes attributes;
  const TriangleMesh loaded = io::loadMesh (path ("sphere.ply"), &attributes);
  expectSameMesh (mesh, loaded);
  EXPECT_TRUE (attributes.labels.empty ());
  EXPECT_TRUE (attributes.colors.empty ());
}

TEST_F (PlyIo, AsciiRoundTripIsExact)
{
  const TriangleMesh mesh = makeTestSphere ();
  io::saveMesh (path ("sphere.ply"), mesh, {}, true);
  EXPECT_EQ (readBytes (path ("sphere.ply")).rfind ("ply\nformat ascii 1.0\n", 0), 0u);
  expectSameMesh (mesh, io::loadMesh (path ("sphere.ply")));
}

TEST_F (PlyIo, LabelsAndColoursRoundTripInBothEncodings)
{
  const TriangleMesh mesh = makeTestSphere ();
  const io::MeshAttributes written = makeAttributes (mesh.vertexCount ());
  for (const bool ascii : {false, true})
  {
    io::saveMesh (path ("labelled.ply"), mesh, written, ascii);
    io::MeshAttributes read;
    const TriangleMesh loaded = io::loadMesh (path ("labelled.ply"), &read);
    expectSameMesh (mesh, loaded);
    EXPECT_EQ (read.labels, written.labels) << (ascii ? "ascii" : "binary");
    EXPECT_EQ (read.colors, written.colors) << (ascii ? "ascii" : "binary");
  }
}

TEST_F (PlyIo, OnlyLabelsWithoutColours)
{
  const TriangleMesh mesh = makeTestSphere ();
  io::MeshAttributes written;
  written.labels.assign (static_cast<std::size_t> (mesh.vertexCount ()), 4);
  io::saveMesh (path ("labels.ply"), mesh, written);
  io::MeshAttributes read;
  io::loadMesh (path ("labels.ply"), &read);
  EXPECT_EQ (read.labels, written.labels);
  EXPECT_TRUE (read.colors.empty ());
}

TEST_F (PlyIo, HandWrittenBigEndianWithOtherElementsAndProperties)
{
  // Elements the reader must skip before and after the vertices, a vertex list property, a
  // face property after the index list, float coordinates, uint indices and a quad.
  std::string file = "ply\nformat binary_big_endian 1.0\ncomment made by hand\n"
                     "element material 2\nproperty uchar shade\nproperty double weight\n"
                     "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                     "property float confidence\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                     "property int label\nproperty list uchar float texcoord\n"
                     "element face 2\nproperty list uchar uint vertex_index\nproperty uchar flags\n"
                     "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (int m = 0; m < 2; ++m)
  {
    appendBigEndian<std::uint8_t> (file, 9);
    appendBigEndian<double> (file, 0.5 * m);
  }
  const float xyz[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5f, 0.5f, 1.25f}};
  for (int v = 0; v < 5; ++v)
  {
    for (float c : xyz[v])
      appendBigEndian<float> (file, c);
    appendBigEndian<float> (file, 0.75f);
    appendBigEndian<std::uint8_t> (file, static_cast<std::uint8_t> (10 * v));
    appendBigEndian<std::uint8_t> (file, static_cast<std::uint8_t> (20 * v));
    appendBigEndian<std::uint8_t> (file, static_cast<std::uint8_t> (250 - v));
    appendBigEndian<std::int32_t> (file, v == 4 ? -70000 : 100000 + v);
    appendBigEndian<std::uint8_t> (file, static_cast<std::uint8_t> (v % 3));  // texcoord list
    for (int k = 0; k < v % 3; ++k)
      appendBigEndian<float> (file, 0.25f * k);
  }
  appendBigEndian<std::uint8_t> (file, 4);  // the quad 0 1 2 3
  for (std::uint32_t i : {0u, 1u, 2u, 3u})
    appendBigEndian<std::uint32_t> (file, i);
  appendBigEndian<std::uint8_t> (file, 1);
  appendBigEndian<std::uint8_t> (file, 3);  // the triangle 1 0 4
  for (std::uint32_t i : {1u, 0u, 4u})
    appendBigEndian<std::uint32_t> (file, i);
  appendBigEndian<std::uint8_t> (file, 2);
  appendBigEndian<std::int32_t> (file, 0);  // the edge
  appendBigEndian<std::int32_t> (file, 1);
  writeBytes (path ("big.ply"), file);

  io::MeshAttributes attributes;
  const TriangleMesh mesh = io::loadMesh (path ("big.ply"), &attributes);
  ASSERT_EQ (mesh.vertexCount (), 5);
  ASSERT_EQ (mesh.faceCount (), 3);
  for (int v = 0; v < 5; ++v)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ (mesh.vertices () (v, c), static_cast<double> (xyz[v][c]));
  Faces expected (3, 3);
  expected << 0, 1, 2, 0, 2, 3, 1, 0, 4;  // the quad fanned around its first corner
  EXPECT_TRUE (mesh.faces () == expected) << mesh.faces ();
  ASSERT_EQ (attributes.labels.size (), 5u);
  EXPECT_EQ (attributes.labels[1], 100001);
  EXPECT_EQ (attributes.labels[4], -70000);
  ASSERT_EQ (attributes.colors.size (), 5u);
  EXPECT_EQ (attributes.colors[3], (std::array<unsigned char, 3>{30, 60, 247}));
}

TEST_F (PlyIo, HandWrittenAsciiWithCrLfCommentsAndPolygons)
{
  const std::string file =
      "ply\r\nformat ascii 1.0\r\ncomment a square pyramid\r\nobj_info nothing\r\n"
      "element vertex 5\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\nproperty float nx\r\n"
      "element face 5\r\nproperty list uchar int vertex_indices\r\nend_header\r\n"
      "0 0 0 1\r\n2 0 0 1\r\n2 2 0 1\r\n0 2 0 1\r\n1 1 1.5e0 1\r\n"
      "4 3 2 1 0\r\n3 0 1 4\r\n3 1 2 4\r\n3 2 3 4\r\n3 3 0 4\r\n";
  writeBytes (path ("pyramid.ply"), file);
  const TriangleMesh mesh = io::loadMesh (path ("pyramid.ply"));
  EXPECT_EQ (mesh.vertexCount (), 5);
  EXPECT_EQ (mesh.faceCount (), 6);
  EXPECT_EQ (mesh.vertices () (4, 2), 1.5);
  // A closed pyramid: V - E + F = 5 - 9 + 6 = 2 (the quad adds a diagonal), no boundary.
  EXPECT_EQ (mesh.topology ().eulerCharacteristic (), 2);
  EXPECT_TRUE (mesh.topology ().boundaryLoops ().empty ());
}

TEST_F (PlyIo, AsciiIntegersWrittenAsFloats)
{
  writeBytes (path ("floats.ply"),
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              "property int label\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
              "0 0 0 1.0\n1 0 0 2\n0 1 0 3.0e0\n3.0 0.0 1 2.0\n");
  io::MeshAttributes attributes;
  const TriangleMesh mesh = io::loadMesh (path ("floats.ply"), &attributes);
  EXPECT_EQ (mesh.faceCount (), 1);
  EXPECT_EQ (attributes.labels, (std::vector<int>{1, 2, 3}));
  writeBytes (path ("half.ply"),
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n");
  EXPECT_TRUE (throwsWith ([&] { io::loadMesh (path ("half.ply")); }, {"half.ply", "'1.5'", "is not an integer"}));
}

TEST_F (PlyIo, VertexOnlyFileIsAPointSet)
{
  writeBytes (path ("points.ply"),
              "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
              "property float z\nend_header\n1 2 3\n4 5 6\n");
  const TriangleMesh mesh = io::loadMesh (path ("points.ply"));
  EXPECT_EQ (mesh.vertexCount (), 2);
  EXPECT_EQ (mesh.faceCount (), 0);
}

TEST_F (PlyIo, TriangleSoupIsWelded)
{
  // Two triangles sharing an edge, each with its own three corners.
  writeBytes (path ("soup.ply"),
              "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
              "0 0 0\n1 0 0\n0 1 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 3 4 5\n");
  const TriangleMesh mesh = io::loadMesh (path ("soup.ply"));
  EXPECT_EQ (mesh.vertexCount (), 4);
  EXPECT_EQ (mesh.faceCount (), 2);
  EXPECT_EQ (mesh.topology ().edges ().rows (), 5);
  EXPECT_EQ (mesh.topology ().componentCount (), 1);
}

TEST_F (ObjIo, RoundTripIsExact)
{
  const TriangleMesh mesh = makeTestSphere ();
  io::saveMesh (path ("sphere.obj"), mesh);
  expectSameMesh (mesh, io::loadMesh (path ("sphere.obj")));
}

TEST_F (ObjIo, PolygonsFaceFormsAndNegativeIndices)
{
  writeBytes (path ("square.obj"),
              "# a square and a roof\nmtllib none.mtl\no square\n"
              "v 0 0 0\nv 1 0 0\nvt 0 0\nvn 0 0 1\nv 1 1 0\n\tv  0 1 0   \n"
              "g group\nusemtl m\ns off\n"
              "f -4/1/1 -3/1/1 -2/1/1 -1/1/1\n"  // a quad of relative v/vt/vn corners
              "v +0.5 0.5 1.0e0 1.0\n"            // with a w coordinate
              "f 1//1 2//1 5//1 # v//vn and a comment\n"
              "f 2/1 3/1 -1/1\r\n"                // v/vt, relative, CRLF
              "l 1 2\np 3\nvp 0.1\n");
  const TriangleMesh mesh = io::loadMesh (path ("square.obj"));
  ASSERT_EQ (mesh.vertexCount (), 5);
  Faces expected (4, 3);
  expected << 0, 1, 2, 0, 2, 3, 0, 1, 4, 1, 2, 4;
  EXPECT_TRUE (mesh.faces () == expected) << mesh.faces ();
  EXPECT_EQ (mesh.vertices () (3, 1), 1.0);
  EXPECT_EQ (mesh.vertices () (4, 0), 0.5);
  EXPECT_EQ (mesh.vertices () (4, 2), 1.0);
}

TEST_F (ObjIo, PatchesCutAlongASeamAreWeldedIntoOneSurface)
{
  // Two charts of a tetrahedron, each with its own copies of the seam vertices (as texture
  // atlas exporters write them): four distinct positions in eight vertex lines.
  writeBytes (path ("charts.obj"),
              "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"   // chart A: faces 1-2 of the tetrahedron
              "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"   // chart B: the same corners again
              "f 1 3 2\nf 1 2 4\nf 5 8 7\nf 6 7 8\n");
  const TriangleMesh mesh = io::loadMesh (path ("charts.obj"));
  EXPECT_EQ (mesh.vertexCount (), 4);
  EXPECT_EQ (mesh.topology ().componentCount (), 1);
  EXPECT_TRUE (mesh.topology ().boundaryLoops ().empty ());
  EXPECT_EQ (mesh.topology ().eulerCharacteristic (), 2);
}

TEST_F (ObjIo, FacesMayComeBeforeTheirVertices)
{
  writeBytes (path ("forward.obj"), "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  const TriangleMesh mesh = io::loadMesh (path ("forward.obj"));
  EXPECT_EQ (mesh.vertexCount (), 3);
  EXPECT_EQ (mesh.faceCount (), 1);
}

TEST_F (OffIo, RoundTripIsExact)
{
  const TriangleMesh mesh = makeTestSphere ();
  io::saveMesh (path ("sphere.off"), mesh);
  EXPECT_EQ (readBytes (path ("sphere.off")).rfind ("OFF\n", 0), 0u);
  expectSameMesh (mesh, io::loadMesh (path ("sphere.off")));
}

TEST_F (OffIo, CountsOnTheKeywordLineCommentsAndColours)
{
  writeBytes (path ("square.off"),
              "OFF 4 1 4 # counts on the keyword's line\n"
              "# a full-line comment\n\n"
              "0 0 0\n1 0 0 # a comment after a vertex\n1 1 0\n0 1 0\n"
              "4 0 1 2 3 255 0 0\n");  // a quad with a colour
  const TriangleMesh mesh = io::loadMesh (path ("square.off"));
  EXPECT_EQ (mesh.vertexCount (), 4);
  ASSERT_EQ (mesh.faceCount (), 2);
  EXPECT_NEAR (mesh.area (), 1.0, 1e-12);
}

TEST_F (OffIo, HeaderlessCoffAndMissingEdgeCount)
{
  writeBytes (path ("headerless.off"), "3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ (io::loadMesh (path ("headerless.off")).faceCount (), 1);
  writeBytes (path ("colour.off"),
              "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n");
  const TriangleMesh mesh = io::loadMesh (path ("colour.off"));
  EXPECT_EQ (mesh.vertexCount (), 3);
  EXPECT_EQ (mesh.vertices () (2, 1), 1.0);
}

TEST_F (StlIo, BinarySoupIsWeldedBackToTheVertexCount)
{
  const TriangleMesh mesh = makeTestSphere ();
  io::saveMesh (path ("sphere.stl"), mesh);
  const std::string bytes = readBytes (path ("sphere.stl"));
  EXPECT_EQ (bytes.size (), 84u + 50u * static_cast<std::size_t> (mesh.faceCount ()));
  const TriangleMesh loaded = io::loadMesh (path ("sphere.stl"));
  EXPECT_EQ (loaded.vertexCount (), mesh.vertexCount ());
  EXPECT_EQ (loaded.faceCount (), mesh.faceCount ());
  // Welded into one closed sphere again, at float precision.
  EXPECT_EQ (loaded.topology ().eulerCharacteristic (), 2);
  EXPECT_EQ (loaded.topology ().componentCount (), 1);
  EXPECT_TRUE (loaded.topology ().boundaryLoops ().empty ());
  EXPECT_NEAR (loaded.area (), mesh.area (), 1e-5 * mesh.area ());
  EXPECT_NEAR ((loaded.boundingBoxMin () - mesh.boundingBoxMin ()).norm (), 0.0, 1e-5);
}

TEST_F (StlIo, AsciiRoundTripIsWelded)
{
  const TriangleMesh mesh = synthetic::makeTorus (2.0, 0.5, 24, 12);
  io::saveMesh (path ("torus.stl"), mesh, {}, true);
  EXPECT_EQ (readBytes (path ("torus.stl")).rfind ("solid", 0), 0u);
  const TriangleMesh loaded = io::loadMesh (path ("torus.stl"));
  EXPECT_EQ (loaded.vertexCount (), mesh.vertexCount ());
  EXPECT_EQ (loaded.topology ().componentGenus ()[0], 1);
  EXPECT_NEAR (loaded.area (), mesh.area (), 1e-5 * mesh.area ());
}

TEST_F (StlIo, BinaryWhoseHeaderSaysSolidIsStillBinary)
{
  std::string file = "solid but actually binary";
  file.resize (80, ' ');
  appendLittleEndian<std::uint32_t> (file, 2);
  const float corners[2][9] = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (const auto& triangle : corners)
  {
    for (int c = 0; c < 3; ++c)
      appendLittleEndian<float> (file, c == 2 ? 1.0f : 0.0f);
    for (float value : triangle)
      appendLittleEndian<float> (file, value);
    appendLittleEndian<std::uint16_t> (file, 0);
  }
  writeBytes (path ("solid_binary.stl"), file);
  const TriangleMesh mesh = io::loadMesh (path ("solid_binary.stl"));
  EXPECT_EQ (mesh.vertexCount (), 4);
  EXPECT_EQ (mesh.faceCount (), 2);
  EXPECT_NEAR (mesh.area (), 1.0, 1e-12);
}

TEST_F (StlIo, HandWrittenAsciiWithTwoSolids)
{
  writeBytes (path ("two.stl"),
              "solid first\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
              "   vertex 0 1 0\n  endloop\n endfacet\nendsolid first\n"
              "solid second\n facet normal 0 0 1\n  outer loop\n   vertex 1 0 0\n   vertex 1 1 0\n"
              "   vertex 0 1 0\n  endloop\n endfacet\nendsolid second\n");
  const TriangleMesh mesh = io::loadMesh (path ("two.stl"));
  EXPECT_EQ (mesh.vertexCount (), 4);
  EXPECT_EQ (mesh.faceCount (), 2);
}

TEST_F (IoFormats, EveryFormatGivesTheSameTorus)
{
  const TriangleMesh torus = synthetic::makeTorus (2.0, 0.5, 30, 10);
  for (const char* name : {"torus.ply", "torus.obj", "torus.off", "torus.stl"})
  {
    io::saveMesh (path (name), torus);
    const TriangleMesh loaded = io::loadMesh (path (name));
    EXPECT_EQ (loaded.vertexCount (), torus.vertexCount ()) << name;
    EXPECT_EQ (loaded.faceCount (), torus.faceCount ()) << name;
    EXPECT_EQ (loaded.topology ().eulerCharacteristic (), 0) << name;
    EXPECT_NEAR (loaded.area (), torus.area (), 1e-5 * torus.area ()) << name;
  }
}

TEST_F (IoFormats, ExtensionIsCaseInsensitive)
{
  const TriangleMesh mesh = makeTestSphere ();
  io::saveMesh (path ("UPPER.PLY"), mesh);
  expectSameMesh (mesh, io::loadMesh (path ("UPPER.PLY")));
}

TEST_F (IoFormats, SavingReplacesAnExistingFileAndLeavesNoTemporaryFile)
{
  io::saveMesh (path ("mesh.obj"), synthetic::makeIcosphere (1.0, 1));
  const TriangleMesh second = makeTestSphere ();
  io::saveMesh (path ("mesh.obj"), second);
  expectSameMesh (second, io::loadMesh (path ("mesh.obj")));
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator (dir_))
  {
    ++entries;
    EXPECT_EQ (entry.path ().filename (), "mesh.obj");
  }
  EXPECT_EQ (entries, 1);
}
