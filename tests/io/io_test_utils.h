#pragma once

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/triangle_mesh.h>

#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace test {

/** \brief A test with a temporary folder of its own, `dir_`, removed after it. */
class TempFolderTest : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    const auto* info = ::testing::UnitTest::GetInstance ()->current_test_info ();
    // Parameterised names contain '/': keep the folder flat so that TearDown removes it all.
    std::string name = std::string (info->test_suite_name ()) + "_" + info->name ();
    std::replace (name.begin (), name.end (), '/', '_');
    dir_ = makeTempDir (name);
  }

  void
  TearDown () override
  {
    std::filesystem::remove_all (dir_);
  }

  /** \brief The path of \a name in the test's folder. */
  std::string
  path (const std::string& name) const
  {
    return (dir_ / name).string ();
  }

  std::filesystem::path dir_;
};

/** \brief Writes \a bytes to \a path as they are. */
inline void
writeBytes (const std::filesystem::path& path, const std::string& bytes)
{
  std::ofstream file (path, std::ios::binary | std::ios::trunc);
  file.write (bytes.data (), static_cast<std::streamsize> (bytes.size ()));
  ASSERT_TRUE (file.good ()) << "cannot write " << path;
}

/** \brief The bytes of \a path. */
inline std::string
readBytes (const std::filesystem::path& path)
{
  std::ifstream file (path, std::ios::binary);
  return std::string (std::istreambuf_iterator<char> (file), std::istreambuf_iterator<char> ());
}

/** \brief Appends \a value to \a out in big-endian byte order. */
template <typename T>
void
appendBigEndian (std::string& out, T value)
{
  unsigned char bytes[sizeof (T)];
  std::memcpy (bytes, &value, sizeof (T));
  const std::uint16_t probe = 1;
  const bool host_little = *reinterpret_cast<const unsigned char*> (&probe) == 1;
  for (std::size_t i = 0; i < sizeof (T); ++i)
    out += static_cast<char> (bytes[host_little ? sizeof (T) - 1 - i : i]);
}

/** \brief Appends \a value to \a out in little-endian byte order. */
template <typename T>
void
appendLittleEndian (std::string& out, T value)
{
  unsigned char bytes[sizeof (T)];
  std::memcpy (bytes, &value, sizeof (T));
  const std::uint16_t probe = 1;
  const bool host_little = *reinterpret_cast<const unsigned char*> (&probe) == 1;
  for (std::size_t i = 0; i < sizeof (T); ++i)
    out += static_cast<char> (bytes[host_little ? i : sizeof (T) - 1 - i]);
}

/** \brief Success when \a action throws KinematicsException whose message contains every
  * one of \a parts; a failure naming what happened otherwise.
  */
template <typename Action>
::testing::AssertionResult
throwsWith (Action&& action, std::initializer_list<std::string> parts)
{
  try
  {
    action ();
  }
  catch (const KinematicsException& error)
  {
    const std::string message = error.what ();
    for (const std::string& part : parts)
      if (message.find (part) == std::string::npos)
        return ::testing::AssertionFailure () << "message \"" << message << "\" lacks \"" << part << "\"";
    return ::testing::AssertionSuccess () << message;
  }
  catch (const std::exception& error)
  {
    return ::testing::AssertionFailure () << "threw another exception type: " << error.what ();
  }
  return ::testing::AssertionFailure () << "did not throw";
}

/** \brief Expects \a a and \a b to have the same triangles and vertices within \a tolerance. */
inline void
expectSameMesh (const TriangleMesh& a, const TriangleMesh& b, double tolerance = 0.0)
{
  ASSERT_EQ (a.vertexCount (), b.vertexCount ());
  ASSERT_EQ (a.faceCount (), b.faceCount ());
  EXPECT_TRUE (a.faces () == b.faces ());
  const double difference = (a.vertices () - b.vertices ()).cwiseAbs ().maxCoeff ();
  EXPECT_LE (difference, tolerance);
}

}  // namespace test
}  // namespace kinematics
}  // namespace pcl
