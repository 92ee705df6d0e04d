// Runs the built kinematic_eval on skeleton files written here, by hand, in the format of
// ../shared/spec/skeleton-json.md.

#include "app_runner.h"
#include "test_data.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

/** A chain 0 - 1 - 2 - 3 - 4 (root and tip at the ends) in F frames: every interior joint bends
  * by 40 degrees over the sequence. Positions in units of a body of bbox diagonal ~ 4.
  */
std::vector<std::vector<Eigen::Vector3d>>
chainPositions (int frames)
{
  std::vector<std::vector<Eigen::Vector3d>> positions (frames);
  for (int f = 0; f < frames; ++f)
  {
    const double bend = (20.0 + 40.0 * f / (frames - 1)) * EIGEN_PI / 180.0;
    double heading = 0.0;
    positions[f].push_back (Eigen::Vector3d (0.0, 0.0, 0.0));
    for (int j = 1; j < 5; ++j)
    {
      heading += j == 1 ? 0.0 : bend;
      positions[f].push_back (positions[f].back () +
                              Eigen::Vector3d (std::cos (heading), std::sin (heading), 0.0));
    }
  }
  return positions;
}

/** skeleton.json text for the chain; \a extra is appended inside the object (e.g. GT fields). */
std::string
chainJson (const std::vector<std::vector<Eigen::Vector3d>>& positions, const std::string& extra)
{
  std::ostringstream out;
  out.precision (17);
  out << "{\"format\": \"pcl_kinematics/skeleton\", \"version\": 1, \"source\": \"test\",\n"
      << "\"frame_count\": " << positions.size () << ",\n\"joints\": [";
  for (int j = 0; j < 5; ++j)
    out << (j ? ", " : "") << "{\"id\": " << j << ", \"name\": \"j" << j
        << "\", \"parent\": " << j - 1 << "}";
  out << "],\n\"bones\": [";
  for (int j = 1; j < 5; ++j)
    out << (j > 1 ? ", " : "") << "{\"parent\": " << j - 1 << ", \"child\": " << j
        << ", \"length\": 1.0}";
  out << "],\n\"positions\": [";
  for (std::size_t f = 0; f < positions.size (); ++f)
  {
    out << (f ? ",\n" : "") << "[";
    for (std::size_t j = 0; j < positions[f].size (); ++j)
      out << (j ? ", " : "") << "[" << positions[f][j].x () << ", " << positions[f][j].y () << ", "
          << positions[f][j].z () << "]";
    out << "]";
  }
  out << "],\n\"intervals\": [[0, " << positions.size () - 1 << "]]" << extra << "}\n";
  return out.str ();
}

void
writeFile (const fs::path& path, const std::string& text)
{
  std::ofstream (path) << text;
}

using Outcome = pcl::kinematics::test::AppOutcome;

class KinematicEval : public ::testing::Test
{
protected:
  void
  SetUp () override
  {
    if (!fs::is_regular_file (pcl::kinematics::test::appPath ("kinematic_eval")))
      GTEST_SKIP () << "kinematic_eval is not built (PCL_KINEMATICS_BUILD_APPS off)";
    dir_ = pcl::kinematics::test::makeTempDir (
        ::testing::UnitTest::GetInstance ()->current_test_info ()->name ());
  }

  void
  TearDown () override
  {
    if (!dir_.empty ())
      fs::remove_all (dir_);
  }

  Outcome
  run (const std::string& arguments) const
  {
    return pcl::kinematics::test::runApp ("kinematic_eval", arguments, dir_);
  }

  std::string
  path (const std::string& name) const
  {
    return "\"" + (dir_ / name).string () + "\"";
  }

  fs::path dir_;
};

constexpr int kFrames = 12;
const char* const kFigures[] = {"joint_error_mean", "joint_error_max", "recall",
                                "precision",        "bone_length_cv",  "interval_hits",
                                "interval_false"};

}  // namespace

TEST_F (KinematicEval, IdenticalFilesGiveZeroErrorAndFullRecallAsJson)
{
  const auto positions = chainPositions (kFrames);
  writeFile (dir_ / "truth.json",
             chainJson (positions, ",\n\"bbox_diagonal\": 4.0, \"topology_changes\": [5]"));
  const Outcome result =
      run ("--estimate " + path ("truth.json") + " --truth " + path ("truth.json") + " --json");
  ASSERT_EQ (result.exit_code, 0) << result.err;
  const nlohmann::json figures = nlohmann::json::parse (result.out);
  ASSERT_TRUE (figures.is_object ());
  EXPECT_EQ (figures.size (), 7u) << result.out;
  for (const char* name : kFigures)
    EXPECT_TRUE (figures.contains (name)) << name;
  EXPECT_DOUBLE_EQ (figures["joint_error_mean"].get<double> (), 0.0);
  EXPECT_DOUBLE_EQ (figures["joint_error_max"].get<double> (), 0.0);
  EXPECT_DOUBLE_EQ (figures["recall"].get<double> (), 1.0);
  EXPECT_DOUBLE_EQ (figures["precision"].get<double> (), 1.0);
  EXPECT_NEAR (figures["bone_length_cv"].get<double> (), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ (figures["interval_hits"].get<double> (), 0.0);  // one interval, one change
  EXPECT_EQ (figures["interval_false"].get<int> (), 0);
  EXPECT_TRUE (result.err.empty ()) << result.err;
}

TEST_F (KinematicEval, UndefinedFiguresAreJsonNull)
{
  writeFile (dir_ / "truth.json",
             chainJson (chainPositions (kFrames), ",\n\"bbox_diagonal\": 4.0"));
  const Outcome result =
      run ("--estimate " + path ("truth.json") + " --truth " + path ("truth.json") + " --json");
  ASSERT_EQ (result.exit_code, 0) << result.err;
  const nlohmann::json figures = nlohmann::json::parse (result.out);
  EXPECT_TRUE (figures["interval_hits"].is_null ()) << result.out;  // no topology changes
  EXPECT_EQ (figures["interval_false"].get<int> (), 0);
}

TEST_F (KinematicEval, ScaleComesFromTheFirstFrameOfTheInput)
{
  // Every estimated joint 0.13 away from the truth: 1% of a 13-long diagonal (3 x 4 x 12 box),
  // 3.25% of the truth's bbox_diagonal of 4.
  auto truth = chainPositions (kFrames);
  auto estimate = truth;
  for (auto& frame : estimate)
    for (auto& position : frame)
      position += Eigen::Vector3d (0.0, 0.0, 0.13);
  writeFile (dir_ / "truth.json", chainJson (truth, ",\n\"bbox_diagonal\": 4.0"));
  writeFile (dir_ / "estimate.json", chainJson (estimate, ""));
  fs::create_directories (dir_ / "seq");
  writeFile (dir_ / "seq" / "frame_0000.off",
             "OFF\n4 4 0\n0 0 0\n3 0 0\n0 4 0\n3 4 12\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  writeFile (dir_ / "seq" / "frame_0001.off",
             "OFF\n4 4 0\n0 0 0\n30 0 0\n0 40 0\n30 40 120\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");

  Outcome result = run ("--estimate " + path ("estimate.json") + " --truth " +
                        path ("truth.json") + " --input " + path ("seq") + " --json");
  ASSERT_EQ (result.exit_code, 0) << result.err;
  nlohmann::json figures = nlohmann::json::parse (result.out);
  EXPECT_NEAR (figures["joint_error_mean"].get<double> (), 1.0, 1e-9);
  EXPECT_NEAR (figures["joint_error_max"].get<double> (), 1.0, 1e-9);

  result = run ("--estimate " + path ("estimate.json") + " --truth " + path ("truth.json") +
                " --json");
  ASSERT_EQ (result.exit_code, 0) << result.err;
  figures = nlohmann::json::parse (result.out);
  EXPECT_NEAR (figures["joint_error_mean"].get<double> (), 3.25, 1e-9);
}

TEST_F (KinematicEval, ReadableTableByDefault)
{
  auto estimate = chainPositions (kFrames);
  for (auto& frame : estimate)
    frame[2] += Eigen::Vector3d (0.0, 0.0, 0.08);  // 2% of s = 4
  writeFile (dir_ / "truth.json",
             chainJson (chainPositions (kFrames), ",\n\"bbox_diagonal\": 4.0"));
  writeFile (dir_ / "estimate.json", chainJson (estimate, ""));
  const Outcome result =
      run ("--estimate " + path ("estimate.json") + " --truth " + path ("truth.json"));
  ASSERT_EQ (result.exit_code, 0) << result.err;
  for (const char* name : kFigures)
    EXPECT_THAT (result.out, HasSubstr (name));
  EXPECT_THAT (result.out, HasSubstr ("0.667 % of s"));  // mean of 0, 2, 0
  EXPECT_THAT (result.out, HasSubstr ("2.000 % of s"));
  EXPECT_THAT (result.out, HasSubstr ("2 j2"));           // the matched pair's line
}

TEST_F (KinematicEval, BadInputIsOneLineOnStderrAndExitCodeTwo)
{
  const auto positions = chainPositions (kFrames);
  writeFile (dir_ / "truth.json", chainJson (positions, ",\n\"bbox_diagonal\": 4.0"));
  writeFile (dir_ / "no_scale.json", chainJson (positions, ""));
  writeFile (dir_ / "short.json", chainJson (chainPositions (kFrames - 2), ""));
  writeFile (dir_ / "broken.json", "{\"format\": \"pcl_kinematics/skeleton\", \"joints\": [");

  auto expectFailure = [&] (const std::string& arguments, const std::string& fragment) {
    const Outcome result = run (arguments);
    EXPECT_EQ (result.exit_code, 2) << arguments;
    EXPECT_TRUE (result.out.empty ()) << result.out;
    EXPECT_THAT (result.err, HasSubstr (fragment)) << arguments;
    ASSERT_FALSE (result.err.empty ());
    EXPECT_EQ (result.err.find ('\n'), result.err.size () - 1) << result.err;
  };
  expectFailure ("--estimate " + path ("missing.json") + " --truth " + path ("truth.json"),
                 "missing.json");
  expectFailure ("--estimate " + path ("broken.json") + " --truth " + path ("truth.json"),
                 "broken.json");
  expectFailure ("--estimate " + path ("short.json") + " --truth " + path ("truth.json"),
                 "frames");
  expectFailure ("--estimate " + path ("truth.json") + " --truth " + path ("no_scale.json"),
                 "scale");
  expectFailure ("--estimate " + path ("truth.json") + " --truth " + path ("truth.json") +
                     " --input " + path ("nothing_here"),
                 "nothing_here");
  expectFailure ("--truth " + path ("truth.json"), "estimate");
}
