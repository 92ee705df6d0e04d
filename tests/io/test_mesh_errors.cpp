// Bad input: every case throws KinematicsException naming the file and the reason, and no
// damaged file crashes the reader.

#include "io_test_utils.h"
#include "test_data.h"

#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <random>

using namespace pcl::kinematics;
using namespace pcl::kinematics::test;

namespace {

class IoErrors : public TempFolderTest
{
protected:
  /** Writes \a bytes as \a name and returns its path. */
  std::string
  file (const std::string& name, const std::string& bytes) const
  {
    writeBytes (path (name), bytes);
    return path (name);
  }

  /** Expects loading \a name (holding \a bytes) to fail with the file name and \a reason. */
  ::testing::AssertionResult
  rejects (const std::string& name, const std::string& bytes, const std::string& reason) const
  {
    const std::string path = file (name, bytes);
    return throwsWith ([&] { io::loadMesh (path); }, {path, reason});
  }
};

const char* const kAsciiPlyHeader = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n";

std::string
binaryPlyTriangle (float bad_coordinate, int third_index)
{
  std::string file = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                     "property float y\nproperty float z\nelement face 1\n"
                     "property list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, bad_coordinate};
  for (float value : xyz)
    appendLittleEndian (file, value);
  appendLittleEndian<std::uint8_t> (file, 3);
  for (int index : {0, 1, third_index})
    appendLittleEndian<std::int32_t> (file, index);
  return file;
}

std::string
binaryStlTriangle (float bad_coordinate)
{
  std::string file (80, ' ');
  appendLittleEndian<std::uint32_t> (file, 1);
  const float values[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, bad_coordinate};
  for (float value : values)
    appendLittleEndian (file, value);
  appendLittleEndian<std::uint16_t> (file, 0);
  return file;
}

/** Bytes that start like a PNG image. */
std::string
pngBytes ()
{
  static const char kSignatureAndHeader[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06\0\0\0";
  std::string bytes (kSignatureAndHeader, sizeof (kSignatureAndHeader) - 1);
  std::mt19937 random (7);
  for (int i = 0; i < 200; ++i)
    bytes += static_cast<char> (random () & 0xff);
  return bytes;
}

}  // namespace

TEST_F (IoErrors, MissingFile)
{
  const std::string path = (dir_ / "absent.ply").string ();
  EXPECT_TRUE (throwsWith ([&] { io::loadMesh (path); }, {path, "does not exist"}));
  const std::string other = (dir_ / "absent.xyz").string ();
  EXPECT_TRUE (throwsWith ([&] { io::loadMesh (other); }, {other, "does not exist"}));
}

TEST_F (IoErrors, DirectoryInsteadOfFile)
{
  std::filesystem::create_directory (dir_ / "folder.obj");
  const std::string path = (dir_ / "folder.obj").string ();
  EXPECT_TRUE (throwsWith ([&] { io::loadMesh (path); }, {path, "is a directory"}));
}

TEST_F (IoErrors, UnsupportedExtension)
{
  EXPECT_TRUE (rejects ("mesh.xyz", "1 2 3\n", "unsupported mesh format '.xyz'"));
  EXPECT_TRUE (rejects ("mesh", "1 2 3\n", "unsupported mesh format"));
}

TEST_F (IoErrors, EmptyFileInEveryFormat)
{
  for (const char* name : {"empty.ply", "empty.obj", "empty.off", "empty.stl"})
    EXPECT_TRUE (rejects (name, "", "the file is empty")) << name;
}

TEST_F (IoErrors, FilesWithoutVertices)
{
  EXPECT_TRUE (rejects ("comments.obj", "# nothing but a comment\ng group\n", "contains no vertices"));
  EXPECT_TRUE (rejects ("zero.off", "OFF\n0 0 0\n", "contains no vertices"));
  EXPECT_TRUE (rejects ("blank.off", "  \n# comment\n", "nothing but blanks"));
  std::string empty_stl (80, ' ');
  appendLittleEndian<std::uint32_t> (empty_stl, 0);
  EXPECT_TRUE (rejects ("zero.stl", empty_stl, "contains no vertices"));
}

TEST_F (IoErrors, TruncatedAsciiPly)
{
  EXPECT_TRUE (rejects ("short.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1 0 0\n0 1", "truncated"));
  EXPECT_TRUE (rejects ("noface.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 1",
                        "truncated"));
  EXPECT_TRUE (rejects ("header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty flo",
                        "no 'end_header'"));
}

TEST_F (IoErrors, BinaryPlyWithAShortBody)
{
  const std::string whole = binaryPlyTriangle (0.0f, 2);
  for (std::size_t cut : {1u, 5u, 13u, 20u})
    EXPECT_TRUE (rejects ("short.ply", whole.substr (0, whole.size () - cut), "binary body is truncated"))
        << "cut " << cut;
}

TEST_F (IoErrors, CountsLargerThanTheFile)
{
  EXPECT_TRUE (rejects ("huge.ply",
                        "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\n"
                        "property float x\nproperty float y\nproperty float z\nend_header\n\1\2\3",
                        "truncated"));
  EXPECT_TRUE (rejects ("huge.off", "OFF\n999999999 1 0\n0 0 0\n", "truncated or corrupt"));
}

TEST_F (IoErrors, TruncatedOffObjAndStl)
{
  EXPECT_TRUE (rejects ("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1", "truncated"));
  EXPECT_TRUE (rejects ("short.obj", "v 0 0 0\nv 1 0 0\nv 0 1", "three coordinates"));
  const std::string stl = binaryStlTriangle (0.0f);
  EXPECT_TRUE (rejects ("short.stl", stl.substr (0, stl.size () - 7), "truncated"));
  EXPECT_TRUE (rejects ("short_ascii.stl",
                        "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n",
                        "truncated"));
}

TEST_F (IoErrors, NanAndInfiniteCoordinates)
{
  const std::string reason = "NaN or infinite";
  EXPECT_TRUE (rejects ("nan.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", reason));
  EXPECT_TRUE (rejects ("inf.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1 0 0\n0 1 -inf\n3 0 1 2\n", reason));
  EXPECT_TRUE (rejects ("overflow.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n",
                        reason));
  EXPECT_TRUE (rejects ("nan_binary.ply", binaryPlyTriangle (std::nanf (""), 2), reason));
  EXPECT_TRUE (rejects ("inf_binary.ply", binaryPlyTriangle (INFINITY, 2), reason));
  EXPECT_TRUE (rejects ("nan.obj", "v 0 0 0\nv NaN 0 0\nv 0 1 0\nf 1 2 3\n", reason));
  EXPECT_TRUE (rejects ("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n", reason));
  EXPECT_TRUE (rejects ("nan.stl", binaryStlTriangle (std::nanf ("")), reason));
  EXPECT_TRUE (rejects ("nan_ascii.stl",
                        "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\n"
                        "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n",
                        reason));
}

TEST_F (IoErrors, FaceIndexOutOfRange)
{
  EXPECT_TRUE (rejects ("range.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                        "uses vertex 3, out of range for 3 vertices"));
  EXPECT_TRUE (rejects ("negative.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
                        "out of range"));
  EXPECT_TRUE (rejects ("range_binary.ply", binaryPlyTriangle (0.0f, 7), "uses vertex 7, out of range"));
  EXPECT_TRUE (rejects ("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: face index 4 is out of range"));
  EXPECT_TRUE (rejects ("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "index 0 is invalid"));
  EXPECT_TRUE (rejects ("relative.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n", "reaches before the first vertex"));
  EXPECT_TRUE (rejects ("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", "uses vertex 5"));
}

TEST_F (IoErrors, FacesWithTooFewCorners)
{
  EXPECT_TRUE (rejects ("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "at least three vertices"));
  EXPECT_TRUE (rejects ("two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "at least 3"));
  EXPECT_TRUE (rejects ("two.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "at least 3"));
}

TEST_F (IoErrors, MalformedNumbers)
{
  EXPECT_TRUE (rejects ("word.obj", "v 0 0 zero\n", "'zero' is not a number"));
  EXPECT_TRUE (rejects ("word.ply", std::string (kAsciiPlyHeader) + "0 0 0\n1 0 0\n0 1 0x\n3 0 1 2\n",
                        "is not a number"));
  EXPECT_TRUE (rejects ("word.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 one 2\n", "is not an integer"));
  EXPECT_TRUE (rejects ("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x3\n", "is not a vertex index"));
}

TEST_F (IoErrors, PlyHeaderProblems)
{
  EXPECT_TRUE (rejects ("noformat.ply", "ply\nelement vertex 0\nend_header\n", "no 'format' line"));
  EXPECT_TRUE (rejects ("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
                        "unknown PLY type 'quad'"));
  EXPECT_TRUE (rejects ("encoding.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
                        "unknown PLY encoding"));
  EXPECT_TRUE (rejects ("noxyz.ply",
                        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                        "end_header\n1 2\n",
                        "no scalar property 'z'"));
  EXPECT_TRUE (rejects ("novertex.ply", "ply\nformat ascii 1.0\nelement point 1\nproperty float x\nend_header\n1\n",
                        "no 'vertex' element"));
}

TEST_F (IoErrors, RandomTextIsNotAMesh)
{
  const std::string text = "Dear reader,\nthis is a letter, not a mesh.\nvery truly yours\n";
  EXPECT_TRUE (rejects ("letter.ply", text, "not a PLY file"));
  EXPECT_TRUE (rejects ("letter.obj", text, "contains no vertices"));
  EXPECT_TRUE (rejects ("letter.off", text, "not an OFF file"));
  EXPECT_TRUE (rejects ("letter.stl", text, "not an STL file"));
  EXPECT_TRUE (rejects ("solid.stl", "solid name\nnonsense follows\n", "line 2: unexpected 'nonsense'"));
}

TEST_F (IoErrors, PngImageIsNotAMesh)
{
  const std::string png = pngBytes ();
  EXPECT_TRUE (rejects ("image.ply", png, "not a PLY file"));
  EXPECT_TRUE (rejects ("image.obj", png, "binary data"));
  EXPECT_TRUE (rejects ("image.off", png, "binary data"));
  EXPECT_TRUE (rejects ("image.stl", png, "not an STL file"));
}

TEST_F (IoErrors, UnsupportedOffVariants)
{
  EXPECT_TRUE (rejects ("binary.off", "OFF BINARY\n", "binary OFF is not supported"));
  EXPECT_TRUE (rejects ("four.off", "4OFF\n1 0 0\n0 0 0 1\n", "not supported"));
}

/** One format of the damaged-file test: a file name and whether to write it as text. */
struct DamageCase
{
  const char* name;
  bool ascii;
};

/** Names the case in test listings (otherwise gtest prints its bytes, pointers included). */
void
PrintTo (const DamageCase& damage_case, std::ostream* out)
{
  *out << damage_case.name;
}

class IoDamagedFiles : public IoErrors, public ::testing::WithParamInterface<DamageCase>
{};

TEST_P (IoDamagedFiles, NeverCrash)
{
  // Every prefix length (sampled) and many single-byte corruptions: each load either succeeds
  // with a valid mesh or throws KinematicsException naming the file.
  const DamageCase format = GetParam ();
  const TriangleMesh torus = synthetic::makeTorus (2.0, 0.5, 12, 6);
  io::MeshAttributes attributes;
  if (std::string (format.name).find (".ply") != std::string::npos)
  {
    attributes.labels.assign (static_cast<std::size_t> (torus.vertexCount ()), 3);
    attributes.colors.assign (static_cast<std::size_t> (torus.vertexCount ()), {1, 2, 3});
  }
  const std::string original = (dir_ / (std::string ("original_") + format.name)).string ();
  io::saveMesh (original, torus, attributes, format.ascii);
  const std::string bytes = readBytes (original);
  const std::string damaged = (dir_ / format.name).string ();

  std::mt19937 random (42);
  int failures = 0;
  int successes = 0;
  const auto tryLoad = [&] (const std::string& content) {
    writeBytes (damaged, content);
    try
    {
      const TriangleMesh mesh = io::loadMesh (damaged);
      EXPECT_GT (mesh.vertexCount (), 0);
      ++successes;
    }
    catch (const KinematicsException& error)
    {
      EXPECT_NE (std::string (error.what ()).find (damaged), std::string::npos) << error.what ();
      ++failures;
    }
  };
  for (std::size_t length = 0; length < bytes.size (); length += 1 + bytes.size () / 97)
    tryLoad (bytes.substr (0, length));
  for (int trial = 0; trial < 150; ++trial)
  {
    std::string corrupted = bytes;
    corrupted[random () % corrupted.size ()] = static_cast<char> (random () & 0xff);
    tryLoad (corrupted);
  }
  tryLoad (bytes);
  EXPECT_GT (failures, 0);
  EXPECT_GT (successes, 0);
}

INSTANTIATE_TEST_SUITE_P (Io, IoDamagedFiles,
                          ::testing::Values (DamageCase{"binary.ply", false}, DamageCase{"ascii.ply", true},
                                             DamageCase{"mesh.obj", false}, DamageCase{"mesh.off", false},
                                             DamageCase{"binary.stl", false}, DamageCase{"ascii.stl", true}),
                          [] (const ::testing::TestParamInfo<DamageCase>& info) {
                            std::string name = info.param.name;
                            name[name.find ('.')] = '_';
                            return name;
                          });

TEST_F (IoErrors, WritingFailuresNameTheFile)
{
  const TriangleMesh mesh = synthetic::makeIcosphere (1.0, 1);
  const std::string missing_folder = (dir_ / "no" / "such" / "mesh.ply").string ();
  EXPECT_TRUE (throwsWith ([&] { io::saveMesh (missing_folder, mesh); }, {missing_folder, "does not exist"}));
  const std::string unknown = (dir_ / "mesh.xyz").string ();
  EXPECT_TRUE (throwsWith ([&] { io::saveMesh (unknown, mesh); }, {unknown, "cannot write the mesh format"}));
  io::MeshAttributes too_few;
  too_few.labels = {1, 2, 3};
  const std::string labelled = (dir_ / "labelled.ply").string ();
  EXPECT_TRUE (throwsWith ([&] { io::saveMesh (labelled, mesh, too_few); }, {labelled, "3 labels for 42 vertices"}));
  EXPECT_FALSE (std::filesystem::exists (labelled));
}

TEST_F (IoErrors, AFailedWriteLeavesNothingBehind)
{
  // The target is a non-empty folder: the rename fails after the data was written.
  std::filesystem::create_directories (dir_ / "taken.ply" / "inside");
  const std::string path = (dir_ / "taken.ply").string ();
  EXPECT_TRUE (throwsWith ([&] { io::saveMesh (path, synthetic::makeIcosphere (1.0, 1)); },
                           {path, "cannot move the written file into place"}));
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator (dir_))
  {
    ++entries;
    EXPECT_EQ (entry.path ().filename (), "taken.ply");
  }
  EXPECT_EQ (entries, 1);
}
