// kinematic_eval: scores an estimated skeleton.json against a ground truth as
// ../shared/EVALUATION.md defines it; a readable table, or one JSON object under --json.

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/evaluation/skeleton_evaluator.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/point_cloud_io.h>
#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/io/skeleton_io.h>

#include <app_main.h>

#include <CLI/CLI.hpp>
#include <pcl/common/common.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace kin = pcl::kinematics;
namespace eval = pcl::kinematics::evaluation;

namespace {

struct Options
{
  std::string estimate;
  std::string truth;
  std::string input;
  bool json = false;
};

/** The scale s and where it came from. */
struct Scale
{
  double value = 0.0;
  std::string origin;
};

/** The bounding-box diagonal of a mesh file's vertices or a point cloud's points (not NaN). */
double
firstFrameDiagonal (const std::string& file)
{
  if (!kin::io::isPointCloudFile (file))
    return kin::io::loadMesh (file).boundingBoxDiagonal ();
  bool has_normals = false;
  const auto cloud = kin::io::loadPointCloud (file, has_normals);
  Eigen::Vector4f low, high;
  pcl::getMinMax3D (*cloud, low, high);  // skips NaN points (the cloud is not dense)
  return (high - low).head<3> ().cast<double> ().norm ();
}

/** EVALUATION.md: s is the bounding-box diagonal of the input's first frame; without an input,
  * the ground truth's own record of it.
  */
Scale
chooseScale (const std::string& input, const kin::Skeleton& truth)
{
  if (!input.empty ())
  {
    const std::vector<std::string> files = kin::io::listSequenceFiles (input);
    const double diagonal = firstFrameDiagonal (files.front ());
    if (!(diagonal > 0.0) || !std::isfinite (diagonal))
      throw kin::KinematicsException ("the first frame has no extent (bounding-box diagonal " +
                                      std::to_string (diagonal) + ")", files.front (), 0);
    return Scale{diagonal, "bounding-box diagonal of " + files.front ()};
  }
  if (truth.bbox_diagonal)
    return Scale{*truth.bbox_diagonal, "bbox_diagonal of the ground truth"};
  throw kin::KinematicsException ("no scale: give --input SEQUENCE, or a ground truth with "
                                  "bbox_diagonal");
}

/** Exactly the seven figure names of EVALUATION.md, in its order; undefined figures are null. */
std::string
formatJson (const eval::EvaluationResult& result)
{
  nlohmann::ordered_json figures;
  figures["joint_error_mean"] = result.joint_error_mean;
  figures["joint_error_max"] = result.joint_error_max;
  figures["recall"] = result.recall;
  figures["precision"] = result.precision;
  figures["bone_length_cv"] = result.bone_length_cv;
  figures["interval_hits"] = result.interval_hits;
  figures["interval_false"] = result.interval_false;
  return figures.dump (2) + "\n";  // dump writes NaN as null
}

std::string
number (double value, const char* format = "%.3f")
{
  if (std::isnan (value))
    return "undefined";
  if (std::isinf (value))
    return "no common frame";
  char text[64];
  std::snprintf (text, sizeof (text), format, value);
  return text;
}

std::string
jointLabel (const kin::Skeleton& skeleton, int id)
{
  return std::to_string (id) + " " + skeleton.joints[id].name;
}

std::string
padded (const std::string& text, std::size_t width)
{
  return text.size () >= width ? text + " " : text + std::string (width - text.size (), ' ');
}

std::string
joinedFrames (const std::vector<int>& frames)
{
  std::string text;
  for (const int frame : frames)
    text += (text.empty () ? "" : ", ") + std::to_string (frame);
  return text.empty () ? "none" : text;
}

void
writePairs (std::ostringstream& out, const std::vector<eval::JointMatch>& pairs,
            const kin::Skeleton& estimate, const kin::Skeleton& truth)
{
  out << "  " << padded ("estimate", 26) << padded ("truth", 26) << "error (% of s)\n";
  for (const eval::JointMatch& pair : pairs)
    out << "  " << padded (jointLabel (estimate, pair.estimate), 26)
        << padded (jointLabel (truth, pair.truth), 26) << number (pair.error) << "\n";
}

void
writeUnmatched (std::ostringstream& out, const std::string& title, const std::vector<int>& counted,
                const std::vector<eval::JointMatch>& matches, bool truth_side,
                const kin::Skeleton& skeleton)
{
  std::string list;
  for (const int id : counted)
  {
    bool matched = false;
    for (const eval::JointMatch& match : matches)
      matched = matched || (truth_side ? match.truth : match.estimate) == id;
    if (!matched)
      list += (list.empty () ? "" : ", ") + jointLabel (skeleton, id);
  }
  out << title << ": " << (list.empty () ? "none" : list) << "\n";
}

std::string
formatTable (const Options& options, const Scale& scale, const kin::Skeleton& estimate,
             const kin::Skeleton& truth, const eval::EvaluationResult& result)
{
  std::ostringstream out;
  out << "estimate  " << options.estimate << " (" << estimate.jointCount () << " joints, "
      << estimate.frameCount () << " frames)\n"
      << "truth     " << options.truth << " (" << truth.jointCount () << " joints, "
      << truth.frameCount () << " frames)\n"
      << "scale s   " << number (scale.value, "%.6g") << " (" << scale.origin << ")\n\n";

  const std::size_t matched = result.matches.size ();
  out << padded ("joint_error_mean", 20) << number (result.joint_error_mean) << " % of s\n"
      << padded ("joint_error_max", 20) << number (result.joint_error_max) << " % of s\n"
      << padded ("recall", 20) << number (result.recall) << "  (" << matched << " of "
      << result.counted_truth.size () << " counted truth joints matched)\n"
      << padded ("precision", 20) << number (result.precision) << "  (" << matched << " of "
      << result.counted_estimate.size () << " counted estimated joints matched)\n"
      << padded ("bone_length_cv", 20) << number (result.bone_length_cv) << " %\n"
      << padded ("interval_hits", 20) << number (result.interval_hits) << "  ("
      << result.hit_changes.size () << " of " << result.topology_changes.size ()
      << " topology changes hit; changes at " << joinedFrames (result.topology_changes) << ")\n"
      << padded ("interval_false", 20) << result.interval_false << "  (false starts: "
      << joinedFrames (result.false_starts) << ")\n\n";

  out << "matched joints (mean distance over the frames where both are known):\n";
  writePairs (out, result.matches, estimate, truth);
  if (!result.dropped.empty ())
  {
    out << "dropped pairs (cost above 5% of s):\n";
    writePairs (out, result.dropped, estimate, truth);
  }
  writeUnmatched (out, "unmatched counted truth joints", result.counted_truth, result.matches,
                  true, truth);
  writeUnmatched (out, "unmatched counted estimated joints", result.counted_estimate,
                  result.matches, false, estimate);
  return out.str ();
}

int
run (const Options& options)
{
  const kin::Skeleton::Ptr estimate =
      std::make_shared<kin::Skeleton> (kin::io::readSkeleton (options.estimate));
  const kin::Skeleton::Ptr truth =
      std::make_shared<kin::Skeleton> (kin::io::readSkeleton (options.truth));
  const Scale scale = chooseScale (options.input, *truth);

  eval::SkeletonEvaluator evaluator;
  evaluator.setInputEstimate (estimate);
  evaluator.setInputTruth (truth);
  evaluator.setScale (scale.value);
  eval::EvaluationResult result;
  try
  {
    evaluator.evaluate (result);
  }
  catch (const kin::KinematicsException& error)
  {
    throw kin::KinematicsException (error.reason () + " (estimate " + options.estimate +
                                    ", truth " + options.truth + ")");
  }
  // Everything is computed before anything is printed: no half report on bad input.
  std::cout << (options.json ? formatJson (result)
                             : formatTable (options, scale, *estimate, *truth, result));
  return 0;
}

}  // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Scores an estimated kinematic structure (skeleton.json) against a ground truth "
               "as EVALUATION.md defines it. Distances are in percent of s, the bounding-box "
               "diagonal of the input's first frame (else the truth's bbox_diagonal).",
               "kinematic_eval"};
  Options options;
  app.add_option ("--estimate", options.estimate, "estimated skeleton.json")->required ();
  app.add_option ("--truth", options.truth, "ground-truth skeleton.json")->required ();
  app.add_option ("--input", options.input,
                  "the input sequence (directory, glob or file) whose first frame gives s (a point cloud: its points)");
  app.add_flag ("--json", options.json,
                "print one JSON object with the seven figures of EVALUATION.md");
  // Bad options or input: one line on stderr and exit code 2 (app_support).
  return pcl::kinematics::apps::runApp (app, argc, argv, [&options] { return run (options); });
}
