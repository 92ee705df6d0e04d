#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace pcl {
namespace kinematics {
namespace test {

/** \brief The shared real data folder (../shared/data, or $PCL_KINEMATICS_DATA_DIR), or an
  * empty path when it is not on this machine.
  */
inline std::filesystem::path
sharedDataDir ()
{
  const char* from_env = std::getenv ("PCL_KINEMATICS_DATA_DIR");
  const std::filesystem::path dir = from_env ? from_env : PCL_KINEMATICS_DATA_DIR;
  return std::filesystem::is_directory (dir) ? dir : std::filesystem::path ();
}

/** \brief A fresh empty folder for one test's files. */
inline std::filesystem::path
makeTempDir (const std::string& name)
{
  const auto dir = std::filesystem::temp_directory_path () / ("pcl_kinematics_test_" + name + "_" +
                                                               std::to_string (::getpid ()));
  std::filesystem::remove_all (dir);
  std::filesystem::create_directories (dir);
  return dir;
}

}  // namespace test
}  // namespace kinematics
}  // namespace pcl

/** Skips the current test when the shared data (or a sub-folder of it) is absent. */
#define PCL_KINEMATICS_REQUIRE_DATA(subdir)                                                     \
  const std::filesystem::path data_dir = ::pcl::kinematics::test::sharedDataDir () / (subdir); \
  if (::pcl::kinematics::test::sharedDataDir ().empty () ||                                     \
      !std::filesystem::exists (data_dir))                                                      \
    GTEST_SKIP () << "shared data folder '" << (subdir) << "' is not on this machine"
