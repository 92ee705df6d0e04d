#include "kinematics_stage.h"

#include <app_main.h>

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/bvh_io.h>
#include <pcl/kinematics/io/gltf_io.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/skeleton_io.h>
#include <pcl/kinematics/kinematics/kinematic_estimator.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <functional>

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

/** Each interval's reference mesh coloured by area, as DIR/labels/interval_NN.ply;
  * labels[i][v] is the area of vertex v in interval i. */
void
writeLabelMeshes (const std::vector<AlignedInterval>& aligned, const std::vector<std::vector<int>>& labels,
                  const std::string& output_dir)
{
  const std::filesystem::path folder = std::filesystem::path (output_dir) / "labels";
  std::filesystem::create_directories (folder);
  for (std::size_t i = 0; i < labels.size (); ++i)
  {
    const AlignedInterval& interval = aligned[i];
    io::MeshAttributes attributes;
    attributes.labels = labels[i];
    for (int label : attributes.labels)
      attributes.colors.push_back (colourOfLabel (label));
    char name[48];
    std::snprintf (name, sizeof (name), "interval_%02zu.ply", i);
    io::saveMesh ((folder / name).string (), interval.referenceMesh (),
                  attributes);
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
  double value = 0.0;
  if (!parseNumber (text, value) || !(value > 0.0))
    throw KinematicsException ("theta_r must be a positive number or 'auto', got '" + text + "'");
  return value;
}

namespace {

KinematicConeEstimator
configureCones (const KinematicsStageOptions& options)
{
  KinematicConeEstimator estimator = recommendedConeSettings ();
  estimator.setAnnulusWidthFraction (options.annulus_width);
  estimator.setFrameStep (options.frame_step);
  estimator.setCompareWithReference (options.compare_with_reference);
  estimator.setNoiseFloor (options.noise_floor);
  estimator.setSymmetricSeedTest (options.symmetric_seed);
  estimator.setMinimumAnnulusRatio (options.minimum_annulus_ratio);
  const std::optional<double> theta_r = parseMergeThreshold (options.theta_r);
  if (theta_r)
    estimator.setMergeThreshold (*theta_r);
  else
    estimator.setAutoMergeThreshold (true);
  return estimator;
}

/** report.json's "theta_r", "cones" and the Step III parameters. */
void
reportCones (const KinematicConeResult& result, const KinematicsStageOptions& options, RunReport& report)
{
  nlohmann::json& json = report.json ();
  json["theta_r"] = result.theta_r;
  json["theta_r_automatic"] = result.automatic_theta_r;
  json["parameters"]["cones"] = {{"theta_r", options.theta_r}, {"annulus_width", options.annulus_width},
                                 {"frame_step", options.frame_step},
                                 {"compare_with_reference", options.compare_with_reference}, {"noise_floor", options.noise_floor},
                                 {"symmetric_seed", options.symmetric_seed},
                                 {"minimum_annulus_ratio", options.minimum_annulus_ratio}};
  nlohmann::json intervals = nlohmann::json::array ();
  for (const IntervalCones& interval : result.intervals)
    intervals.push_back ({{"interval", {interval.interval.begin, interval.interval.end}},
                          {"reference_frame", interval.reference_frame},
                          {"rejected_leaves", interval.rejected_leaves},
                          {"cones", describeCones (interval)}});
  json["cones"] = intervals;
}

/** report.json's "segmentation": per interval, its cylinders and every area. */
nlohmann::json
describeSegmentation (const std::vector<IntervalSegmentation>& segmentations)
{
  nlohmann::json intervals = nlohmann::json::array ();
  for (const IntervalSegmentation& segmentation : segmentations)
  {
    nlohmann::json areas = nlohmann::json::array ();
    for (const SurfaceArea& area : segmentation.areas)
      areas.push_back ({{"label", area.label},
                        {"kind", toString (area.kind)},
                        {"chain", area.chain_kind == ChainKind::Cone ? "cone" : "cylinder"},
                        {"chain_index", area.chain},
                        {"vertex_count", area.vertices.size ()},
                        {"joint", area.joint}});
    intervals.push_back ({{"interval", {segmentation.interval.begin, segmentation.interval.end}},
                          {"cylinders", segmentation.cylinder_count},
                          {"areas", areas}});
  }
  return intervals;
}

/** report.json's "skeleton": what the tree holds and how much of it was inferred. */
nlohmann::json
describeSkeleton (const KinematicStructure& structure)
{
  const Skeleton& skeleton = structure.skeleton;
  int inferred = 0;
  for (const auto& frame : structure.skeleton.inferred)
    inferred += static_cast<int> (std::count (frame.begin (), frame.end (), true));
  const auto tips = std::count (structure.is_tip.begin (), structure.is_tip.end (), true);
  return {{"file", "skeleton.json"},
          {"joints", skeleton.jointCount ()},
          {"tips", tips},
          {"bones", skeleton.bones.size ()},
          {"root", skeleton.root ()},
          {"inferred_positions", inferred},
          {"carried_positions", structure.carried_positions},
          {"short_bones_united", structure.short_bones_united},
          {"straight_joints_removed", structure.straight_joints_removed},
          {"bone_fit_rms", structure.bone_fit_rms}};
}

}  // namespace

void
runConeStage (const std::vector<AlignedInterval>& aligned, const KinematicsStageOptions& options,
              const std::string& output_dir, const ProgressCallback& progress, RunReport& report)
{
  report.beginStage ("cones");
  KinematicConeEstimator estimator = configureCones (options);
  estimator.setInputIntervals (aligned);
  estimator.setProgressCallback (progress);
  KinematicConeResult result;
  estimator.estimate (result);
  std::vector<std::vector<int>> labels;
  for (const IntervalCones& interval : result.intervals)
    labels.push_back (interval.labels);
  writeLabelMeshes (aligned, labels, output_dir);
  reportCones (result, options, report);
}

KinematicStructure
estimateStructure (const std::vector<AlignedInterval>& aligned, const KinematicsStageOptions& options,
                   const ProgressCallback& progress)
{
  KinematicEstimator estimator;
  estimator.setConeEstimator (configureCones (options));
  estimator.setMinimumBend (options.minimum_bend);
  estimator.setMinimumFitGain (options.minimum_fit_gain);
  estimator.setCoincidentJointDistance (options.coincident_joint_distance);
  estimator.setMinimumArticulation (options.minimum_articulation);
  estimator.setMinimumBoneLength (options.minimum_bone_length);
  estimator.setSplitTwoPartAreas (options.split_areas);
  estimator.setSplitJointAreas (options.split_joint_areas);
  estimator.setFitPartsToInput (options.fit_parts_to_input);
  estimator.setMinimumIntervalsSeen (options.minimum_intervals);
  estimator.setInputIntervals (aligned);
  estimator.setProgressCallback (progress);
  KinematicStructure structure;
  estimator.estimate (structure);
  return structure;
}

namespace {

/** The body's surface in input frame \a frame: the input mesh, or Step II's frame where the
  * interval kept no input. */
const TriangleMesh&
restSurface (const std::vector<AlignedInterval>& aligned, int frame)
{
  for (const AlignedInterval& interval : aligned)
    if (interval.interval.contains (frame))
      return interval.input ? (*interval.input)[frame] : interval.frames[frame - interval.interval.begin];
  throw KinematicsException ("no interval holds frame " + std::to_string (frame), {}, frame);
}

}  // namespace

void
writeSkeletonStage (const std::vector<AlignedInterval>& aligned, KinematicStructure structure,
                    const KinematicsStageOptions& options, const std::string& source, const std::string& output_dir,
                    RunReport& report)
{
  report.json ()["parameters"]["skeleton"] = {{"minimum_bend", options.minimum_bend},
                                              {"minimum_fit_gain", options.minimum_fit_gain},
                                              {"coincident_joint_distance", options.coincident_joint_distance},
                                              {"minimum_articulation", options.minimum_articulation},
                                              {"minimum_bone_length", options.minimum_bone_length},
                                              {"split_areas", options.split_areas},
                                              {"split_joint_areas", options.split_joint_areas},
                                              {"fit_parts_to_input", options.fit_parts_to_input},
                                              {"minimum_intervals", options.minimum_intervals},
                                              {"frames_per_second", options.frames_per_second}};
  std::vector<std::vector<int>> labels;
  for (const IntervalSegmentation& segmentation : structure.segmentations)
    labels.push_back (segmentation.labels);
  writeLabelMeshes (aligned, labels, output_dir);
  reportCones (structure.cones, options, report);
  report.json ()["segmentation"] = describeSegmentation (structure.segmentations);
  report.json ()["skeleton"] = describeSkeleton (structure);
  for (const std::string& warning : structure.warnings)
    report.warn ("kinematics: " + warning);
  structure.skeleton.source = source;
  structure.measured.source = source;
  io::writeSkeleton ((std::filesystem::path (output_dir) / "measured_skeleton.json").string (), structure.measured);
  // The rigs are extras: a skeleton they cannot animate (no frame with every joint known) is
  // still the result, so their failure is a warning, not the run's.
  const double frame_time = 1.0 / options.frames_per_second;
  const auto writeRig = [&report] (const std::string& file, const std::function<void ()>& write) {
    try
    {
      write ();
    }
    catch (const KinematicsException& e)
    {
      report.warn (file + " not written: " + e.what ());
    }
  };
  const std::filesystem::path folder (output_dir);
  writeRig ("skeleton.bvh", [&] { io::writeBvh ((folder / "skeleton.bvh").string (), structure.skeleton, {frame_time}); });
  writeRig ("rig.gltf", [&] {
    io::writeGltf ((folder / "rig.gltf").string (), structure.skeleton,
                   restSurface (aligned, io::rigRestFrame (structure.skeleton)), {frame_time});
  });
  io::writeSkeleton ((std::filesystem::path (output_dir) / "skeleton.json").string (), structure.skeleton);
}

}  // namespace apps
}  // namespace kinematics
}  // namespace pcl
