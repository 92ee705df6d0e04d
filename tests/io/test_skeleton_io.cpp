// skeleton.json (../shared/spec/skeleton-json.md): round trips, the spec's own example, and
// clear errors for malformed JSON and schema violations.

#include "io_test_utils.h"
#include "test_data.h"

#include <pcl/kinematics/io/skeleton_io.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace pcl::kinematics;
using namespace pcl::kinematics::test;

namespace {

// The example of the spec, verbatim.
const char* const kSpecExample = R"({
  "format": "pcl_kinematics/skeleton",
  "version": 1,
  "source": "capture/*.ply",
  "frame_count": 3,
  "joints": [
    {"id": 0, "name": "joint_0", "parent": -1},
    {"id": 1, "name": "joint_1", "parent": 0},
    {"id": 2, "name": "leaf_0",  "parent": 1}
  ],
  "bones": [
    {"parent": 0, "child": 1, "length": 0.412},
    {"parent": 1, "child": 2, "length": 0.280}
  ],
  "positions": [
    [[0.0, 1.0, 0.0], [0.0, 0.6, 0.1], [0.0, 0.3, 0.2]],
    [[0.0, 1.0, 0.0], [0.1, 0.6, 0.1], [0.2, 0.4, 0.2]],
    [[0.0, 1.0, 0.0], [0.2, 0.6, 0.1], null]
  ],
  "intervals": [[0, 1], [2, 2]]
})";

Skeleton
makeGroundTruth ()
{
  Skeleton skeleton;
  skeleton.source = "synthetic human, seed 3, \"quoted\" \u00e9";
  skeleton.joints = {{0, "pelvis", -1}, {1, "spine", 0}, {2, "left_hip", 0}, {3, "left_knee", 2}};
  skeleton.bones = {{0, 1, 0.31}, {0, 2, 0.1 / 3.0}, {2, 3, 0.45}};
  for (int f = 0; f < 4; ++f)
  {
    std::vector<Skeleton::Position> frame;
    for (int j = 0; j < 4; ++j)
      if (f == 2 && j == 3)
        frame.emplace_back ();  // the knee is hidden in frame 2
      else
        frame.emplace_back (Eigen::Vector3d (0.1 * j + 1e-9 * f, 1.0 / (j + 1.0), -f * 0.7));
    skeleton.positions.push_back (frame);
  }
  skeleton.intervals = {{0, 1}, {2, 3}};
  skeleton.topology_changes = {2};
  skeleton.articulated = {false, true, true, true};
  skeleton.height = 1.8;
  skeleton.bbox_diagonal = 2.0 / 3.0;
  return skeleton;
}

void
expectSameSkeleton (const Skeleton& a, const Skeleton& b)
{
  EXPECT_EQ (a.source, b.source);
  ASSERT_EQ (a.jointCount (), b.jointCount ());
  for (int j = 0; j < a.jointCount (); ++j)
  {
    EXPECT_EQ (a.joints[j].id, b.joints[j].id);
    EXPECT_EQ (a.joints[j].name, b.joints[j].name);
    EXPECT_EQ (a.joints[j].parent, b.joints[j].parent);
  }
  ASSERT_EQ (a.bones.size (), b.bones.size ());
  for (std::size_t i = 0; i < a.bones.size (); ++i)
  {
    EXPECT_EQ (a.bones[i].parent, b.bones[i].parent);
    EXPECT_EQ (a.bones[i].child, b.bones[i].child);
    EXPECT_EQ (a.bones[i].length, b.bones[i].length);  // exact: the writer prints round-trip digits
  }
  ASSERT_EQ (a.frameCount (), b.frameCount ());
  for (int f = 0; f < a.frameCount (); ++f)
    for (int j = 0; j < a.jointCount (); ++j)
    {
      ASSERT_EQ (a.positions[f][j].has_value (), b.positions[f][j].has_value ()) << f << " " << j;
      if (a.positions[f][j])
      {
        EXPECT_EQ (*a.positions[f][j], *b.positions[f][j]);
      }
    }
  EXPECT_EQ (a.inferred, b.inferred);
  EXPECT_EQ (a.intervals, b.intervals);
  EXPECT_EQ (a.topology_changes, b.topology_changes);
  EXPECT_EQ (a.articulated, b.articulated);
  EXPECT_EQ (a.height, b.height);
  EXPECT_EQ (a.bbox_diagonal, b.bbox_diagonal);
}

/** The spec example with one change applied to its JSON. */
std::string
mutated (const std::function<void (nlohmann::json&)>& change)
{
  nlohmann::json document = nlohmann::json::parse (kSpecExample);
  change (document);
  return document.dump ();
}

}  // namespace

TEST (SkeletonJson, ReadsTheExampleOfTheSpec)
{
  const Skeleton skeleton = io::parseSkeleton (kSpecExample);
  EXPECT_EQ (skeleton.source, "capture/*.ply");
  ASSERT_EQ (skeleton.jointCount (), 3);
  EXPECT_EQ (skeleton.joints[2].name, "leaf_0");
  EXPECT_EQ (skeleton.root (), 0);
  ASSERT_EQ (skeleton.bones.size (), 2u);
  EXPECT_DOUBLE_EQ (skeleton.bones[1].length, 0.28);
  ASSERT_EQ (skeleton.frameCount (), 3);
  EXPECT_FALSE (skeleton.positions[2][2].has_value ());
  ASSERT_TRUE (skeleton.positions[1][2].has_value ());
  EXPECT_DOUBLE_EQ ((*skeleton.positions[1][2]).y (), 0.4);
  EXPECT_EQ (skeleton.intervals, (std::vector<Interval>{{0, 1}, {2, 2}}));
  EXPECT_TRUE (skeleton.topology_changes.empty ());
  EXPECT_FALSE (skeleton.height.has_value ());
}

TEST (SkeletonJson, RoundTripWithNullPositionsAndGroundTruthFields)
{
  const Skeleton written = makeGroundTruth ();
  const std::string text = io::formatSkeleton (written);
  expectSameSkeleton (written, io::parseSkeleton (text));
  // The layout of the spec: format and version, positions null where unknown.
  const nlohmann::json document = nlohmann::json::parse (text);
  EXPECT_EQ (document["format"], "pcl_kinematics/skeleton");
  EXPECT_EQ (document["version"], 1);
  EXPECT_EQ (document["frame_count"], 4);
  EXPECT_TRUE (document["positions"][2][3].is_null ());
  EXPECT_EQ (document["intervals"], nlohmann::json::parse ("[[0, 1], [2, 3]]"));
  EXPECT_EQ (document["bones"][1]["child"], 2);
  EXPECT_EQ (document["articulated"], nlohmann::json::parse ("[false, true, true, true]"));
}

TEST (SkeletonJson, FileRoundTrip)
{
  const auto dir = makeTempDir ("SkeletonJson_file");
  const std::string path = (dir / "skeleton.json").string ();
  const Skeleton written = makeGroundTruth ();
  io::writeSkeleton (path, written);
  expectSameSkeleton (written, io::readSkeleton (path));
  std::filesystem::remove_all (dir);
}

TEST (SkeletonJson, GroundTruthFieldsAreWrittenOnlyWhenSet)
{
  Skeleton estimate = makeGroundTruth ();
  estimate.topology_changes.clear ();
  estimate.articulated.clear ();
  estimate.height.reset ();
  estimate.bbox_diagonal.reset ();
  const std::string text = io::formatSkeleton (estimate);
  const nlohmann::json document = nlohmann::json::parse (text);
  for (const char* key : {"topology_changes", "articulated", "height", "bbox_diagonal", "inferred"})
    EXPECT_FALSE (document.contains (key)) << key;
  for (const char* key : {"format", "version", "source", "frame_count", "joints", "bones", "positions", "intervals"})
    EXPECT_TRUE (document.contains (key)) << key;
  expectSameSkeleton (estimate, io::parseSkeleton (text));
}

TEST (SkeletonJson, InferredPositionsAreMarkedPerFrameAndJoint)
{
  Skeleton estimate = makeGroundTruth ();
  estimate.inferred.assign (4, std::vector<bool> (4, false));
  estimate.inferred[1][3] = estimate.inferred[3][0] = true;
  const std::string text = io::formatSkeleton (estimate);
  const nlohmann::json document = nlohmann::json::parse (text);
  EXPECT_EQ (document["inferred"][1], nlohmann::json::parse ("[false, false, false, true]"));
  EXPECT_EQ (document["inferred"][3][0], true);
  expectSameSkeleton (estimate, io::parseSkeleton (text));

  // An inferred position must be a position.
  estimate.inferred[2][3] = true;  // the knee is unknown in frame 2
  EXPECT_TRUE (throwsWith ([&] { io::formatSkeleton (estimate); }, {"joint 3 in frame 2 is marked inferred but has no position"}));
}

TEST (SkeletonJson, UnknownFieldsAreIgnored)
{
  const std::string text = mutated ([] (nlohmann::json& d) {
    d["generator"] = {{"name", "other tool"}, {"version", 7}};
    d["joints"][0]["colour"] = "red";
  });
  EXPECT_EQ (io::parseSkeleton (text).jointCount (), 3);
}

TEST (SkeletonJson, AnEmptySkeletonRoundTrips)
{
  Skeleton empty;
  const Skeleton read = io::parseSkeleton (io::formatSkeleton (empty));
  EXPECT_EQ (read.jointCount (), 0);
  EXPECT_EQ (read.frameCount (), 0);
}

TEST (SkeletonJson, MalformedJsonNamesTheOriginAndThePlace)
{
  EXPECT_TRUE (throwsWith ([] { io::parseSkeleton ("{\"format\": \"pcl_kinematics/skeleton\",\n \"version\": }",
                                                   "mine.json"); },
                           {"mine.json", "invalid JSON", "line 2"}));
  EXPECT_TRUE (throwsWith ([] { io::parseSkeleton ("", "blank.json"); }, {"blank.json", "invalid JSON"}));
  EXPECT_TRUE (throwsWith ([] { io::parseSkeleton ("[1, 2]", "array.json"); }, {"array.json", "must be a JSON object"}));
}

TEST (SkeletonJson, SchemaViolationsNameTheField)
{
  using Json = nlohmann::json;
  const struct
  {
    std::function<void (Json&)> change;
    std::string expected;
  } cases[] = {
      {[] (Json& d) { d["format"] = "something/else"; }, "field 'format': is 'something/else'"},
      {[] (Json& d) { d.erase ("format"); }, "missing field 'format'"},
      {[] (Json& d) { d["version"] = 2; }, "field 'version': is 2"},
      {[] (Json& d) { d.erase ("frame_count"); }, "missing field 'frame_count'"},
      {[] (Json& d) { d["frame_count"] = 4; }, "field 'positions': has 3 frames but 'frame_count' is 4"},
      {[] (Json& d) { d["frame_count"] = 2.5; }, "field 'frame_count': expected an integer"},
      {[] (Json& d) { d["joints"] = "none"; }, "field 'joints': expected an array, found string"},
      {[] (Json& d) { d["joints"][1]["parent"] = "0"; }, "field 'joints[1].parent': expected an integer, found string"},
      {[] (Json& d) { d["joints"][2].erase ("id"); }, "missing field 'joints[2].id'"},
      {[] (Json& d) { d["joints"][1]["parent"] = -1; }, "2 roots"},
      {[] (Json& d) { d["joints"][0]["parent"] = 2; }, "0 roots"},
      {[] (Json& d) { d["joints"][1]["parent"] = 2; }, "joint 1 is on a parent cycle"},
      {[] (Json& d) { d["joints"][1]["id"] = 5; }, "joint 1 has id 5"},
      {[] (Json& d) { d["bones"][0]["length"] = nullptr; }, "field 'bones[0].length': expected a number, found null"},
      {[] (Json& d) { d["bones"][1]["parent"] = 0; }, "does not link a joint to its parent"},
      {[] (Json& d) { d["bones"][1]["length"] = -1.0; }, "negative"},
      {[] (Json& d) { d["positions"][1].erase (0); }, "field 'positions[1]': has 2 entries for 3 joints"},
      {[] (Json& d) { d["positions"][0][1] = Json::array ({1.0, 2.0}); }, "field 'positions[0][1]': expected null or [x, y, z]"},
      {[] (Json& d) { d["positions"][0][1][2] = "z"; }, "field 'positions[0][1]': expected a number, found string"},
      {[] (Json& d) { d["intervals"] = Json::parse ("[[0, 0], [2, 2]]"); }, "intervals do not cover"},
      {[] (Json& d) { d["intervals"][0] = 0; }, "field 'intervals[0]': expected [begin, end]"},
      {[] (Json& d) { d["articulated"] = Json::array ({true}); }, "'articulated' has 1 entries for 3 joints"},
      {[] (Json& d) { d["inferred"] = Json::parse ("[[false, false, false]]"); }, "'inferred' has 1 frames for 3"},
      {[] (Json& d) { d["inferred"] = Json::parse ("[[false], [false], [false]]"); }, "'inferred' has 1 entries in frame 0 for 3 joints"},
      {[] (Json& d) { d["inferred"] = Json::parse ("[[false, 0, false], [], []]"); }, "field 'inferred[0][1]': expected true or false"},
      {[] (Json& d) { d["articulated"] = Json::array ({true, 1, false}); }, "field 'articulated[1]': expected true or false"},
      {[] (Json& d) { d["topology_changes"] = Json::array ({7}); }, "field 'topology_changes[0]': frame 7 is outside 0..2"},
      {[] (Json& d) { d["height"] = -1.0; }, "field 'height': must be a positive number"},
      {[] (Json& d) { d["bbox_diagonal"] = "big"; }, "field 'bbox_diagonal': expected a number, found string"},
  };
  for (const auto& entry : cases)
  {
    const std::string text = mutated (entry.change);
    EXPECT_TRUE (throwsWith ([&] { io::parseSkeleton (text, "truth.json"); }, {"truth.json: ", entry.expected}))
        << entry.expected;
  }
}

TEST (SkeletonJson, FileErrorsNameTheFile)
{
  const auto dir = makeTempDir ("SkeletonJson_errors");
  const std::string missing = (dir / "missing.json").string ();
  EXPECT_TRUE (throwsWith ([&] { io::readSkeleton (missing); }, {missing, "does not exist"}));
  const std::string empty = (dir / "empty.json").string ();
  writeBytes (empty, "");
  EXPECT_TRUE (throwsWith ([&] { io::readSkeleton (empty); }, {empty, "empty"}));
  const std::string broken = (dir / "broken.json").string ();
  writeBytes (broken, "{\"format\": ");
  EXPECT_TRUE (throwsWith ([&] { io::readSkeleton (broken); }, {broken, "invalid JSON"}));

  // An invalid skeleton is not written, and nothing is left behind.
  Skeleton two_roots = makeGroundTruth ();
  two_roots.joints[1].parent = -1;
  two_roots.bones.erase (two_roots.bones.begin ());
  const std::string out = (dir / "out.json").string ();
  EXPECT_TRUE (throwsWith ([&] { io::writeSkeleton (out, two_roots); }, {out, "roots"}));
  EXPECT_FALSE (std::filesystem::exists (out));
  Skeleton nan_position = makeGroundTruth ();
  nan_position.positions[1][1] = Eigen::Vector3d (std::nan (""), 0.0, 0.0);
  EXPECT_TRUE (throwsWith ([&] { io::writeSkeleton (out, nan_position); }, {out, "non-finite position"}));
  const std::string no_folder = (dir / "no" / "skeleton.json").string ();
  EXPECT_TRUE (throwsWith ([&] { io::writeSkeleton (no_folder, makeGroundTruth ()); }, {no_folder, "does not exist"}));
  std::filesystem::remove_all (dir);
}
