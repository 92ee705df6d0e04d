#include "cone_stage.h"

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/kinematics/kinematic_cone_estimator.h>

#include <array>
#include <cmath>
#include <filesystem>

namespace pcl {
namespace kinematics {
namespace apps {
namespace {

/** A colour per area id that neighbouring ids do not share; grey for undefined. */
std::array<unsigned char, 3>
colourOfLabel (int label)
{
  if (label < 0)
    return {90, 90, 90};
  // Golden-ratio hue steps keep consecutive ids far apart on the colour wheel.
  const double hue = std::fmod (0.618033988749895 * label, 1.0) * 6.0;
  const int sector = static_cast<int> (hue);
  const double f = hue - sector;
  const auto c = [] (double x) { return static_cast<unsigned char> (60 + 180 * x); };
  switch (sector)
  {
    case 0: return {c (1), c (f), c (0)};
    case 1: return {c (1 - f), c (1), c (0)};
    case 2: return {c (0), c (1), c (f)};
    case 3: return {c (0), c (1 - f), c (1)};
    case 4: return {c (f), c (0), c (1)};
    default: return {c (1), c (0), c (1 - f)};
  }
}

void
writeLabelMeshes (const std::vector<AlignedInterval>& aligned, const KinematicConeResult& result,
                  const std::string& output_dir)
{
  const std::filesystem::path folder = std::filesystem::path (output_dir) / "labels";
  std::filesystem::create_directories (folder);
  for (std::size_t i = 0; i < result.intervals.size (); ++i)
  {
    const AlignedInterval& interval = aligned[i];
    const int reference = interval.reference_frame - interval.interval.begin;
    io::MeshAttributes attributes;
    attributes.labels = result.intervals[i].labels;
    for (int label : attributes.labels)
      attributes.colors.push_back (colourOfLabel (label));
    const std::string number = std::to_string (i);
    const std::string name = "interval_" + std::string (number.size () < 2 ? 2 - number.size () : 0, '0') + number + ".ply";
    io::saveMesh ((folder / name).string (), interval.frames[reference], attributes);
  }
}

nlohmann::json
describeCones (const IntervalCones& interval)
{
  nlohmann::json cones = nlohmann::json::array ();
  for (const KinematicCone& cone : interval.cones)
  {
    nlohmann::json areas = nlohmann::json::array ();
    for (const ConeArea& area : cone.areas)
      areas.push_back ({{"label", area.label}, {"kind", toString (area.kind)}});
    cones.push_back ({{"leaf_vertex", cone.leaf_vertex},
                      {"leaf_position", {cone.leaf_position.x (), cone.leaf_position.y (), cone.leaf_position.z ()}},
                      {"mapped", cone.mapped},
                      {"track", cone.track},
                      {"annulus_count", cone.cone.annulusCount ()},
                      {"areas", areas}});
  }
  return cones;
}

}  // namespace

std::optional<double>
parseMergeThreshold (const std::string& text)
{
  if (text == "auto")
    return std::nullopt;
  std::size_t used = 0;
  double value = 0.0;
  try
  {
    value = std::stod (text, &used);
  }
  catch (const std::exception&)
  {
    used = 0;
  }
  if (used == 0 || used != text.size () || !(value > 0.0) || !std::isfinite (value))
    throw KinematicsException ("theta_r must be a positive number or 'auto', got '" + text + "'");
  return value;
}

KinematicConeResult
runConeStage (const std::vector<AlignedInterval>& aligned, const ConeStageOptions& options,
              const std::string& output_dir, const ProgressCallback& progress, RunReport& report)
{
  report.beginStage ("cones");
  KinematicConeEstimator estimator;
  estimator.setInputIntervals (aligned);
  estimator.setAnnulusWidthFraction (options.annulus_width);
  const std::optional<double> theta_r = parseMergeThreshold (options.theta_r);
  if (theta_r)
    estimator.setMergeThreshold (*theta_r);
  else
    estimator.setAutoMergeThreshold (true);
  estimator.setProgressCallback (progress);
  KinematicConeResult result;
  estimator.estimate (result);

  writeLabelMeshes (aligned, result, output_dir);
  nlohmann::json& json = report.json ();
  json["theta_r"] = result.theta_r;
  json["theta_r_automatic"] = result.automatic_theta_r;
  json["parameters"]["cones"] = {{"theta_r", options.theta_r}, {"annulus_width", options.annulus_width}};
  nlohmann::json intervals = nlohmann::json::array ();
  for (const IntervalCones& interval : result.intervals)
    intervals.push_back ({{"interval", {interval.interval.begin, interval.interval.end}},
                          {"reference_frame", interval.reference_frame},
                          {"rejected_leaves", interval.rejected_leaves},
                          {"cones", describeCones (interval)}});
  json["cones"] = intervals;
  return result;
}

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
