// kinematic_estimate: a mesh sequence in, its kinematic structure out (Steps I-III of
// Mukasa et al. 2014): load, denoise (noisy captures only), topology (Step I), alignment
// (Step II), kinematics (Step III: cones, cylinders, the joint tree, fixed bone lengths),
// written as skeleton.json.
#include "kinematics_stage.h"
#include "run_report.h"

#include <app_main.h>
#include <progress_bar.h>
#include <sequence_output.h>

#include <pcl/kinematics/alignment/geodesic_aligner.h>
#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/surface_denoiser.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/point_cloud_io.h>
#include <pcl/kinematics/io/point_cloud_mesher.h>
#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/topology/topology_segmenter.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <thread>

using namespace pcl::kinematics;

namespace {

/** The built-in input when --input is not given: a synthetic human whose hand touches its
  * body for a while (so Step I has topology changes to find). */
constexpr const char* kDemoPreset = "human";
constexpr int kDemoFrames = 40;
constexpr int kDemoSeed = 1;

struct Options
{
  std::string input;
  std::string output;
  std::string stop_after = "skeleton";
  int threads = 0;
  bool quiet = false;
  // Meshing point clouds, before Step I
  int poisson_depth = io::PointCloudMesher::kDefaultDepth;
  int normal_neighbours = io::PointCloudMesher::kDefaultNormalNeighbours;
  double cloud_smoothing = io::PointCloudMesher::kDefaultSmoothing;
  double cloud_smoothing_threshold = io::PointCloudMesher::kDefaultSmoothingThreshold;
  // Denoising, before Step I
  int denoise_iterations = SurfaceDenoiser::kDefaultMaxIterations;
  double denoise_roughness = SurfaceDenoiser::kDefaultTargetRoughness;
  // Step I
  int bins = 100;
  std::string mu_method = "sampled";
  int mu_samples = 64;
  std::string geodesic = "dijkstra";
  std::string mu_weighting = "area";
  double minimum_drop = TopologySegmenter ().getMinimumDrop ();
  double drop_ratio = TopologySegmenter ().getDropRatio ();
  int baseline_window = TopologySegmenter ().getBaselineWindow ();
  bool topology_signature = TopologySegmenter ().getUseTopologySignature ();
  int max_glitch_frames = TopologySegmenter ().getMaximumGlitchFrames ();
  // Step II
  double leaf_radius = LeafDetector ().getRadius ();
  double leaf_prominence = LeafDetector ().getMinimumProminence ();
  int arap_iterations = GeodesicAligner ().getArapIterations ();
  std::string constraint_weight = "auto";
  int refinement_rounds = GeodesicAligner ().getRefinementRounds ();
  double refinement_relaxation = GeodesicAligner ().getRefinementRelaxation ();
  int rigidity_passes = GeodesicAligner ().getRigidityPasses ();
  int max_bridged_frames = GeodesicAligner ().getMaxBridgedFrames ();
  double guess_weight = GeodesicAligner ().getGuessWeight ();
  double coordinate_compression = GeodesicAligner ().getCoordinateCompression ();
  // Step III
  apps::KinematicsStageOptions cones;
};

const std::map<std::string, MuMethod> kMuMethods = {{"sampled", MuMethod::Sampled}, {"exact", MuMethod::Exact}};
const std::map<std::string, GeodesicMethod> kGeodesicMethods = {
    {"dijkstra", GeodesicMethod::Dijkstra}, {"fmm", GeodesicMethod::FastMarching}};
const std::map<std::string, MuWeighting> kWeightings = {{"area", MuWeighting::Area}, {"vertex", MuWeighting::Vertex}};

MeshSequence::ConstPtr
loadInput (const Options& options, apps::ProgressBar& bar, apps::RunReport& report)
{
  if (!options.input.empty ())
  {
    report.beginStage ("load");
    io::PointCloudMesher cloud_mesher;
    cloud_mesher.setDepth (options.poisson_depth);
    cloud_mesher.setNormalNeighbours (options.normal_neighbours);
    cloud_mesher.setSmoothing (options.cloud_smoothing);
    cloud_mesher.setSmoothingThreshold (options.cloud_smoothing_threshold);
    auto sequence = std::make_shared<MeshSequence> (io::loadMeshSequence (options.input, cloud_mesher, bar.callback ()));
    report.json ()["input"] = options.input;
    if (io::isPointCloudFile (sequence->source (0)))
      report.json ()["parameters"]["point_cloud_meshing"] = {{"poisson_depth", options.poisson_depth},
                                                             {"normal_neighbours", options.normal_neighbours},
                                                             {"smoothing", options.cloud_smoothing},
                                                             {"smoothing_threshold", options.cloud_smoothing_threshold}};
    return sequence;
  }
  report.beginStage ("generate");
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset (kDemoPreset);
  generator.setFrameCount (kDemoFrames);
  generator.setSeed (kDemoSeed);
  generator.setContact (true);
  generator.setThreads (options.threads > 0 ? options.threads
                                            : static_cast<int> (std::max (1u, std::thread::hardware_concurrency ())));
  generator.setProgressCallback (bar.callback ());
  synthetic::SyntheticSequence demo;
  generator.generate (demo);
  report.json ()["input"] = std::string ("synthetic:") + kDemoPreset + ",frames=" +
                            std::to_string (kDemoFrames) + ",seed=" + std::to_string (kDemoSeed) + ",contact";
  report.json ()["ground_truth_topology_changes"] = demo.ground_truth.topology_changes;
  return std::make_shared<MeshSequence> (std::move (demo.frames));
}

void
describeSequence (const MeshSequence& sequence, apps::RunReport& report)
{
  nlohmann::json vertex_counts = nlohmann::json::array ();
  for (int f = 0; f < sequence.size (); ++f)
  {
    const TriangleMesh& mesh = sequence[f];
    vertex_counts.push_back (mesh.vertexCount ());
    const MeshTopology& topology = mesh.topology ();
    const MeshDiagnostics& diagnostics = topology.diagnostics ();
    const std::string where = "frame " + std::to_string (f) + " (" + sequence.source (f) + "): ";
    // A vertex that no triangle uses is a component of its own, but not a surface.
    const int surfaces = topology.componentCount () - diagnostics.unreferenced_vertices;
    if (surfaces > 1)
      report.warn (where + std::to_string (surfaces) + " connected surfaces; mu is computed per surface");
    if (diagnostics.unreferenced_vertices == 1)
      report.warn (where + "1 vertex belongs to no triangle (it is no part of any surface)");
    else if (diagnostics.unreferenced_vertices > 1)
      report.warn (where + std::to_string (diagnostics.unreferenced_vertices) +
                   " vertices belong to no triangle (they are no part of any surface)");
    if (diagnostics.non_manifold_edges > 0)
      report.warn (where + std::to_string (diagnostics.non_manifold_edges) + " non-manifold edges");
    if (!diagnostics.degenerate_faces.empty () || !diagnostics.duplicate_faces.empty ())
      report.warn (where + std::to_string (diagnostics.degenerate_faces.size ()) + " degenerate and " +
                   std::to_string (diagnostics.duplicate_faces.size ()) + " duplicate faces ignored");
  }
  report.json ()["frame_count"] = sequence.size ();
  report.json ()["vertex_counts"] = vertex_counts;
  report.json ()["shares_connectivity"] = sequence.sharesConnectivity ();
  if (sequence.size () == 1)
    report.warn ("the sequence has one frame only: no motion to estimate a structure from");
}

/** Smooths the frames rougher than --denoise-roughness (SurfaceDenoiser) and reports what it
  * found and did; a clean sequence comes back unchanged. */
MeshSequence::ConstPtr
denoiseInput (const MeshSequence::ConstPtr& sequence, const Options& options, apps::ProgressBar& bar,
              apps::RunReport& report)
{
  report.beginStage ("denoise");
  SurfaceDenoiser denoiser;
  denoiser.setInputSequence (sequence);
  denoiser.setMaxIterations (options.denoise_iterations);
  denoiser.setTargetRoughness (options.denoise_roughness);
  denoiser.setThreads (options.threads);
  denoiser.setProgressCallback (bar.callback ());
  const int rough = denoiser.measure ();
  MeshSequence::ConstPtr result = sequence;
  if (rough > 0)
  {
    auto denoised = std::make_shared<MeshSequence> ();
    denoiser.denoise (*denoised);
    result = denoised;
  }

  nlohmann::json& json = report.json ();
  json["parameters"]["denoise"] = {{"max_iterations", options.denoise_iterations},
                                   {"target_roughness", options.denoise_roughness}};
  json["denoise"] = {{"input_roughness", denoiser.getInputRoughness ()}, {"iterations", denoiser.getIterations ()}};
  if (rough > 0 && rough < sequence->size ())
    report.warn ("denoise: " + std::to_string (rough) + " of " + std::to_string (sequence->size ()) +
                 " frames were rough enough to be smoothed (--denoise-roughness); the others were left as they were");
  return result;
}

/** What Step I hands to Step II. */
struct TopologyResult
{
  std::vector<Interval> intervals;
  std::vector<int> glitch_frames;     ///< frames kept inside an interval whose topology is a glitch
  std::vector<Eigen::VectorXd> mu;    ///< eq. (1) per frame, reused by Step II
};

TopologyResult
runTopology (const MeshSequence::ConstPtr& sequence, const Options& options, apps::ProgressBar& bar,
             apps::RunReport& report)
{
  report.beginStage ("topology");
  TopologySegmenter segmenter;
  segmenter.setInputSequence (sequence);
  segmenter.setHistogramBins (options.bins);
  MuFunction mu_function;
  mu_function.setMethod (kMuMethods.at (options.mu_method));
  mu_function.setSampleCount (options.mu_samples);
  mu_function.setGeodesicMethod (kGeodesicMethods.at (options.geodesic));
  mu_function.setWeighting (kWeightings.at (options.mu_weighting));
  segmenter.setMuFunction (mu_function);
  segmenter.setMinimumDrop (options.minimum_drop);
  segmenter.setDropRatio (options.drop_ratio);
  segmenter.setBaselineWindow (options.baseline_window);
  segmenter.setUseTopologySignature (options.topology_signature);
  segmenter.setMaximumGlitchFrames (options.max_glitch_frames);
  segmenter.setThreads (options.threads);
  segmenter.setProgressCallback (bar.callback ());
  TopologyResult result;
  segmenter.segment (result.intervals);
  result.glitch_frames = segmenter.getGlitchFrames ();

  nlohmann::json& json = report.json ();
  json["parameters"]["topology"] = {
      {"histogram_bins", options.bins},       {"mu_method", options.mu_method},
      {"mu_samples", options.mu_samples},     {"geodesic", options.geodesic},
      {"mu_weighting", options.mu_weighting}, {"minimum_drop", options.minimum_drop},
      {"drop_ratio", options.drop_ratio},     {"baseline_window", options.baseline_window},
      {"topology_signature", options.topology_signature}, {"max_glitch_frames", options.max_glitch_frames}};
  json["intervals"] = nlohmann::json::array ();
  for (const Interval& interval : result.intervals)
    json["intervals"].push_back ({interval.begin, interval.end});
  json["correlations"] = segmenter.getCorrelations ();
  json["cut_frames"] = segmenter.getCutFrames ();
  json["glitch_frames"] = result.glitch_frames;
  const std::vector<TopologySignature>& signatures = segmenter.getSignatures ();
  nlohmann::json signature_list = nlohmann::json::array ();
  for (const TopologySignature& signature : signatures)
    signature_list.push_back ({{"components", signature.components}, {"genus", signature.genus}});
  json["topology_signatures"] = signature_list;
  for (const int f : result.glitch_frames)
    report.warn ("frame " + std::to_string (f) + " (" + sequence->source (f) + "): " +
                 std::to_string (signatures[f].components) + " surfaces of genus " + std::to_string (signatures[f].genus) +
                 ", unlike the rest of its interval; kept in it as a reconstruction glitch (--max-glitch-frames 0 cuts it)");
  result.mu = segmenter.getMu ();
  return result;
}

nlohmann::json
point (const Eigen::Vector3d& p)
{
  return nlohmann::json::array ({p.x (), p.y (), p.z ()});
}

/** Step II with ARAP constraint weight \a constraint_weight; \a leaf_counts receives the
  * leaves detected in every frame. */
std::vector<AlignedInterval>
alignIntervals (const MeshSequence::ConstPtr& sequence, const TopologyResult& topology, const Options& options,
                double constraint_weight, apps::ProgressBar& bar, std::vector<int>& leaf_counts)
{
  GeodesicAligner aligner;
  aligner.setInputSequence (sequence);
  aligner.setIntervals (topology.intervals);
  aligner.setGlitchFrames (topology.glitch_frames);
  aligner.setMu (topology.mu);
  aligner.setLeafRadius (options.leaf_radius);
  aligner.setLeafProminence (options.leaf_prominence);
  aligner.setArapIterations (options.arap_iterations);
  aligner.setConstraintWeight (constraint_weight);
  aligner.setRefinementRounds (options.refinement_rounds);
  aligner.setRefinementRelaxation (options.refinement_relaxation);
  aligner.setRigidityPasses (options.rigidity_passes);
  aligner.setMaxBridgedFrames (options.max_bridged_frames);
  aligner.setGuessWeight (options.guess_weight);
  aligner.setCoordinateCompression (options.coordinate_compression);
  aligner.setThreads (options.threads);
  aligner.setProgressCallback (bar.callback ());
  std::vector<AlignedInterval> aligned;
  aligner.align (aligned);
  leaf_counts = aligner.getLeafCounts ();
  return aligned;
}

/** Step II's results: the aligned meshes as DIR/aligned/frame_NNNN.ply (one per input frame)
  * and the "alignment" section of the report. */
void
writeAlignment (const MeshSequence& input, const std::vector<AlignedInterval>& aligned,
                const std::vector<int>& leaf_counts, const Options& options, double constraint_weight,
                apps::RunReport& report)
{
  // One PLY per input frame (earlier runs' results were removed by prepareOutput ()).
  const std::filesystem::path folder = std::filesystem::path (options.output) / "aligned";
  std::filesystem::create_directories (folder);
  for (const AlignedInterval& result : aligned)
    for (int f = result.interval.begin; f <= result.interval.end; ++f)
      io::saveMesh ((folder / apps::sequenceFrameName (f)).string (), result.frames[f - result.interval.begin]);

  nlohmann::json& json = report.json ();
  json["parameters"]["alignment"] = {{"leaf_radius", options.leaf_radius},
                                     {"leaf_prominence", options.leaf_prominence},
                                     {"arap_iterations", options.arap_iterations},
                                     {"constraint_weight", constraint_weight},
                                     {"refinement_rounds", options.refinement_rounds},
                                     {"refinement_relaxation", options.refinement_relaxation},
                                     {"rigidity_passes", options.rigidity_passes},
                                     {"max_bridged_frames", options.max_bridged_frames},
                                     {"guess_weight", options.guess_weight},
                                     {"coordinate_compression", options.coordinate_compression}};
  nlohmann::json section;
  section["folder"] = "aligned";
  section["leaf_counts"] = leaf_counts;
  section["intervals"] = nlohmann::json::array ();
  for (const AlignedInterval& result : aligned)
  {
    nlohmann::json entry;
    entry["interval"] = {result.interval.begin, result.interval.end};
    entry["reference_frame"] = result.reference_frame;
    entry["deformed"] = result.deformed;
    entry["vertex_count"] = result.frames.empty () ? 0 : result.frames[0].vertexCount ();
    entry["leaf_count"] = result.leaves.size ();
    nlohmann::json leaves = nlohmann::json::array ();
    for (const Leaf& leaf : result.leaves)
    {
      nlohmann::json positions = nlohmann::json::array ();
      for (std::size_t i = 0; i < leaf.track.size (); ++i)
        positions.push_back (point (input[result.interval.begin + static_cast<int> (i)].vertex (leaf.track[i])));
      leaves.push_back ({{"reference_vertex", leaf.reference_vertex},
                         {"reference_position", point (input[result.reference_frame].vertex (leaf.reference_vertex))},
                         {"track", leaf.track},
                         {"positions", positions}});
    }
    entry["leaves"] = leaves;
    entry["residuals"] = result.residuals;
    entry["warnings"] = result.warnings;
    section["intervals"].push_back (entry);
    for (const std::string& warning : result.warnings)
      report.warn ("alignment, interval [" + std::to_string (result.interval.begin) + ", " +
                   std::to_string (result.interval.end) + "]: " + warning);
  }
  json["alignment"] = section;
}

/** --constraint-weight "auto": the weights tried. Less ARAP stiffness (a larger weight) lets
  * a bent limb's reference follow its matches instead of sliding along its axis, but lets a
  * trunk's surface slide round the body; which wins depends on the body (doc/kinematics.md). */
constexpr std::array<double, 3> kAutoConstraintWeights = {0.03, 0.05, 0.1};

/** "0.03, 0.05 and 0.1": kAutoConstraintWeights in words, for --help. */
std::string
describeAutoConstraintWeights ()
{
  std::string text;
  for (std::size_t i = 0; i < kAutoConstraintWeights.size (); ++i)
  {
    char number[32];
    std::snprintf (number, sizeof (number), "%g", kAutoConstraintWeights[i]);
    text += (i == 0 ? "" : i + 1 == kAutoConstraintWeights.size () ? " and " : ", ") + std::string (number);
  }
  return text;
}

/** The constraint weights that --constraint-weight \a text asks for: all of
  * kAutoConstraintWeights for "auto", otherwise the one number.
  * \throws KinematicsException for anything else. */
std::vector<double>
parseConstraintWeights (const std::string& text)
{
  if (text == "auto")
    return {kAutoConstraintWeights.begin (), kAutoConstraintWeights.end ()};
  double value = 0.0;
  if (!apps::parseNumber (text, value) || !(value >= 1e-9 && value <= 1e9))
    throw KinematicsException ("the constraint weight must be a number in [1e-9, 1e9] or 'auto', got '" + text + "'");
  return {value};
}

/** Steps II and III with one constraint weight. */
struct Candidate
{
  double constraint_weight = 0.0;
  std::vector<AlignedInterval> aligned;
  std::vector<int> leaf_counts;
  std::optional<KinematicStructure> structure;
};

/** Steps II and III, and their results written. With several constraint weights, each is
  * aligned and its structure estimated, and the one whose measured joints the fixed-length
  * skeleton fits best (the smallest KinematicStructure::bone_fit_rms) is kept: Step II's
  * errors show up as joints that do not stay at fixed distances. A sequence that Step II passes
  * through (shared connectivity) does not depend on the weight, so it is run once. */
void
runAlignmentAndKinematics (const MeshSequence::ConstPtr& sequence, const TopologyResult& topology,
                           const Options& options, apps::ProgressBar& bar, apps::RunReport& report)
{
  const std::vector<double> weights = parseConstraintWeights (options.constraint_weight);
  std::optional<Candidate> best;
  nlohmann::json tried = nlohmann::json::array ();
  std::string first_failure;
  for (const double weight : weights)
  {
    Candidate candidate;
    candidate.constraint_weight = weight;
    report.beginStage ("alignment");
    candidate.aligned = alignIntervals (sequence, topology, options, weight, bar, candidate.leaf_counts);
    const bool deformed = std::any_of (candidate.aligned.begin (), candidate.aligned.end (),
                                       [] (const AlignedInterval& a) { return a.deformed; });
    const bool choosing = weights.size () > 1 && deformed;
    if (options.stop_after == "skeleton" || choosing)
    {
      // A run that stops before the skeleton still needs it to choose the weight.
      report.beginStage (options.stop_after == "skeleton" ? "kinematics" : "constraint_weight_choice");
      try
      {
        candidate.structure = apps::estimateStructure (candidate.aligned, options.cones, bar.callback ());
      }
      catch (const KinematicsException& e)
      {
        // One weight's failure is not the run's while another weight succeeds.
        if (!choosing)
          throw;
        if (first_failure.empty ())
          first_failure = e.what ();
        tried.push_back ({{"constraint_weight", weight}, {"error", e.what ()}});
        continue;
      }
    }
    if (choosing)
      tried.push_back ({{"constraint_weight", weight}, {"bone_fit_rms", candidate.structure->bone_fit_rms}});
    if (!best || (candidate.structure && candidate.structure->bone_fit_rms < best->structure->bone_fit_rms))
      best = std::move (candidate);
    if (!deformed)
      break;
  }
  if (!best)
    throw KinematicsException (first_failure);

  writeAlignment (*sequence, best->aligned, best->leaf_counts, options, best->constraint_weight, report);
  nlohmann::json& alignment = report.json ()["parameters"]["alignment"];
  alignment["constraint_weight_automatic"] = options.constraint_weight == "auto";
  if (!tried.empty ())
    report.json ()["alignment"]["constraint_weight_candidates"] = tried;
  if (options.stop_after == "cones")
    apps::runConeStage (best->aligned, options.cones, options.output, bar.callback (), report);
  else if (options.stop_after == "skeleton")
    apps::writeSkeletonStage (best->aligned, std::move (*best->structure), options.cones,
                              report.json ()["input"].get<std::string> (), options.output, report);
}

/** The sub-folders of the output that hold a run's frames: Step II's meshes and the labels. */
constexpr std::array<const char*, 2> kResultFolders{"aligned", "labels"};

/** The files in \a output that a run writes: its reports and its frames in kResultFolders. */
std::vector<std::filesystem::path>
resultFiles (const std::string& output)
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files{fs::path (output) / "report.json", fs::path (output) / "skeleton.json",
                              fs::path (output) / "measured_skeleton.json", fs::path (output) / "skeleton.bvh",
                              fs::path (output) / "rig.gltf"};
  const std::regex result_name ("(frame_[0-9]+|interval_[0-9]+)\\.ply");
  for (const char* folder : kResultFolders)
    if (fs::is_directory (fs::path (output) / folder))
      for (const auto& entry : fs::directory_iterator (fs::path (output) / folder))
        if (entry.is_regular_file () && std::regex_match (entry.path ().filename ().string (), result_name))
          files.push_back (entry.path ());
  return files;
}

/** Checks the output folder before any work, and removes an earlier run's results from it so
  * that a run that fails leaves no stale report beside new frames. */
void
prepareOutput (const std::string& output)
{
  namespace fs = std::filesystem;
  if (fs::exists (output) && !fs::is_directory (output))
    throw KinematicsException ("--output '" + output + "' is a file, not a folder");
  fs::create_directories (output);
  for (const fs::path& path : resultFiles (output))
    fs::remove (path);
}

/** After a failed run: removes what it wrote, and the folder itself if the run made it, so
  * that no half-written result is left behind. */
void
discardOutput (const std::string& output, bool folder_was_there)
{
  namespace fs = std::filesystem;
  std::error_code ignored;  // the run's own error is the one to report
  if (!folder_was_there)
  {
    fs::remove_all (output, ignored);
    return;
  }
  for (const fs::path& path : resultFiles (output))
    fs::remove (path, ignored);
  for (const char* folder : kResultFolders)
    fs::remove (fs::path (output) / folder, ignored);  // only if empty
}

/** Steps I–III into the prepared output folder. */
int
runIntoOutput (const Options& options)
{
  apps::ProgressBar bar (!options.quiet);
  apps::RunReport report;
  report.json ()["parameters"]["threads"] = options.threads;

  const MeshSequence::ConstPtr input = loadInput (options, bar, report);
  describeSequence (*input, report);
  const MeshSequence::ConstPtr sequence = denoiseInput (input, options, bar, report);
  const TopologyResult topology = runTopology (sequence, options, bar, report);
  if (options.stop_after != "topology")
    runAlignmentAndKinematics (sequence, topology, options, bar, report);
  bar.finish ();

  const std::string report_path = (std::filesystem::path (options.output) / "report.json").string ();
  report.write (report_path);
  if (!options.quiet)
    std::fprintf (stderr, "wrote %s\n", report_path.c_str ());
  return 0;
}

int
run (const Options& options)
{
  const bool folder_was_there = std::filesystem::exists (options.output);
  prepareOutput (options.output);
  try
  {
    return runIntoOutput (options);
  }
  catch (...)
  {
    discardOutput (options.output, folder_was_there);
    throw;
  }
}

}  // namespace

int
main (int argc, char** argv)
{
  Options options;
  CLI::App app ("Estimates the kinematic structure (joint tree, joint positions per frame, bone "
                "lengths) of a moving body from a sequence of surface meshes.",
                "kinematic_estimate");
  app.add_option ("-i,--input", options.input,
                  "The mesh sequence: a folder, a glob such as 'capture/*.ply', or one file "
                  "(PLY, OBJ, OFF, STL meshes, or PCD point clouds, which are meshed first; frames ordered "
                  "by the number in the name). Without it, a built-in synthetic human (40 frames, seed 1, "
                  "a hand touching the body)");
  app.add_option ("-o,--output", options.output, "Folder for report.json and the results")->required ();
  app.add_option ("--stop-after", options.stop_after, "Last stage to run")
      ->check (CLI::IsMember ({"topology", "alignment", "cones", "skeleton"}))
      ->capture_default_str ();
  app.add_option ("--threads", options.threads, "Worker threads (0: all cores)")
      ->check (CLI::NonNegativeNumber)
      ->capture_default_str ();
  app.add_flag ("-q,--quiet", options.quiet, "No progress on stderr");
  app.add_option ("--fps", options.cones.frames_per_second,
                  "Frames per second of the capture, for the animations of skeleton.bvh and rig.gltf (the meshes carry no clock)")
      ->check (CLI::Range (1e-6, 1e6))
      ->capture_default_str ();
  // Tuning options show their defaults in --help, grouped by the stage they tune.
  const auto optionIn = [&app] (const std::string& group) {
    return [&app, group] (const std::string& name, auto& value, const std::string& help) {
      return app.add_option (name, value, help)->capture_default_str ()->group (group);
    };
  };
  const auto clouds = optionIn ("Point clouds (PCD input, meshed before Step I; beyond the paper)");
  clouds ("--poisson-depth", options.poisson_depth,
          "Octree depth of the Poisson surface made of each cloud: 2^depth cells across the body "
          "(7: 11,000-14,000 vertices on a human; each step up gives up to four times the vertices, "
          "if the cloud has the points for them)")
      ->check (CLI::Range (4, 12));
  clouds ("--normal-neighbours", options.normal_neighbours,
          "Neighbours of each point whose plane gives its normal, where the cloud has none")
      ->check (CLI::Range (3, 1000));
  clouds ("--cloud-smoothing", options.cloud_smoothing,
          "Radius of the moving-least-squares smoothing of a noisy cloud without normals, in normal "
          "neighbourhoods (0: off; on noisy clouds it raised recall a little and the error more, "
          "doc/point_clouds.md)")
      ->check (CLI::Range (0.0, 10.0));
  clouds ("--cloud-smoothing-threshold", options.cloud_smoothing_threshold,
          "With --cloud-smoothing, clouds whose noise in point spacings (the residual of local "
          "quadratic fits) exceeds this are smoothed (0: every cloud); clean clouds measure 0.05-0.14")
      ->check (CLI::NonNegativeNumber);
  const auto denoise = optionIn ("Denoising (before Step I; beyond the paper)");
  denoise ("--denoise-iterations", options.denoise_iterations,
           "Most Taubin smoothing steps per frame for frames rougher than --denoise-roughness (0: off)")
      ->check (CLI::Range (0, 10000));
  denoise ("--denoise-roughness", options.denoise_roughness,
           "Frames whose roughness (the median second difference of the normal Laplacian, in mean edge "
           "lengths) is above this are smoothed down to it; clean reconstructions measure 0.01-0.05")
      ->check (CLI::Range (1e-6, 10.0));
  const auto step1 = optionIn ("Step I (topology)");
  step1 ("--bins", options.bins, "Bins of the mu histogram (Eq. 2)")->check (CLI::Range (2, 100000));
  step1 ("--mu", options.mu_method, "mu evaluation: sampled (Hilaga et al.) or exact (Eq. 1)")
      ->check (CLI::IsMember ({"sampled", "exact"}));
  step1 ("--mu-samples", options.mu_samples, "Base vertices of the sampled mu")->check (CLI::Range (1, 4096));
  step1 ("--geodesic", options.geodesic, "Geodesic distances: dijkstra or fmm (fast marching)")
      ->check (CLI::IsMember ({"dijkstra", "fmm"}));
  step1 ("--mu-weighting", options.mu_weighting, "Weight of each vertex in mu: area or vertex")
      ->check (CLI::IsMember ({"area", "vertex"}));
  step1 ("--min-drop", options.minimum_drop, "Smallest 1 - C(H(t), H(t+1)) that can cut")
      ->check (CLI::Range (0.0, 2.0));
  step1 ("--drop-ratio", options.drop_ratio, "A cut's drop must exceed this many local medians")
      ->check (CLI::Range (1.0, 1e9));
  step1 ("--baseline-window", options.baseline_window, "Frames each side forming the local median")
      ->check (CLI::Range (1, 100000));
  step1 ("--topology-signature", options.topology_signature,
         "Also cut where a frame's components or genus change (beyond the paper)");
  step1 ("--max-glitch-frames", options.max_glitch_frames,
         "A topology that lasts at most this many frames between two runs of the same topology (or at "
         "an end of the sequence) is a reconstruction glitch and cuts nothing (0: every change cuts)")
      ->check (CLI::NonNegativeNumber);
  const auto step2 = optionIn ("Step II (alignment)");
  step2 ("--leaf-radius", options.leaf_radius,
         "A leaf is the largest mu within this geodesic radius (fraction of sqrt(area))")
      ->check (CLI::Range (0.0, 10.0));
  step2 ("--leaf-prominence", options.leaf_prominence, "Smallest prominence of a leaf in normalised mu")
      ->check (CLI::Range (0.0, 1.0));
  step2 ("--arap-iterations", options.arap_iterations, "ARAP iterations per frame with the geodesic matches")
      ->check (CLI::Range (1, 100000));
  step2 ("--constraint-weight", options.constraint_weight,
         "ARAP constraint weight lambda, or 'auto': Steps II and III run with " +
             describeAutoConstraintWeights () +
             " and keep the structure whose joints the fixed bone lengths fit best (Step II once per "
             "weight)")
      ->check (apps::validatorFrom ([] (const std::string& text) { parseConstraintWeights (text); }, "NUMBER|auto"));
  step2 ("--max-bridged-frames", options.max_bridged_frames,
         "Longest run of frames a leaf is followed by its nearest vertex where no leaf candidate matches "
         "it (eq. 3); 0: the paper's tracking, which drops the leaf")
      ->check (CLI::Range (0, 1000));
  step2 ("--refinement-rounds", options.refinement_rounds, "Closest-point ARAP rounds after the geodesic one")
      ->check (CLI::Range (0, 1000));
  step2 ("--refinement-relaxation", options.refinement_relaxation,
         "Over-relaxation of the closest-point rounds: each round but the last moves the surface this many "
         "times as far as its ARAP iteration did (1: plain rounds)")
      ->check (apps::validatorFrom (
          [] (const std::string& text) {
            double factor = 0.0;
            if (!apps::parseNumber (text, factor))
              throw std::invalid_argument ("not a number: " + text);
            GeodesicAligner ().setRefinementRelaxation (factor);
          },
          "FLOAT in (0, 2)"));
  step2 ("--rigidity-passes", options.rigidity_passes,
         "Alignments of each interval again with the ARAP edges softened where the last one bent the surface, "
         "so that the reference bends at its joints (0: once, as the paper; each pass costs one alignment; "
         "intervals of fewer than " + std::to_string (kRigidityPassMinimumFrames) + " frames are aligned once)")
      ->check (CLI::Range (0, 100));
  step2 ("--guess-weight", options.guess_weight,
         "Weight of the distance from the neighbouring frame's position in the match of eq. (5), against "
         "the squared geodesic-coordinate distance per leaf (0: nearest coordinates only, as the paper)")
      ->check (CLI::Range (0.0, 1e9));
  step2 ("--coordinate-compression", options.coordinate_compression,
         "Geodesic coordinates x become c log(1 + x/c) in the match, c this fraction of the diagonal, so "
         "that near leaves weigh more than far ones (0: off, as the paper; 0.3 helps noisy captures, "
         "doc/alignment.md)")
      ->check (CLI::Range (0.0, 100.0));
  const auto step3 = optionIn ("Step III (kinematics)");
  step3 ("--theta-r", options.cones.theta_r,
         "Merge threshold theta_r of eq. (12), or 'auto' (the value that maximises the clustered "
         "sub-surfaces)")
      ->check (apps::validatorFrom ([] (const std::string& text) { apps::parseMergeThreshold (text); }, "NUMBER|auto"));
  step3 ("--annulus-width", options.cones.annulus_width,
         "Annulus width as a fraction of the largest leaf distance")
      ->check (CLI::Range (0.005, 0.5));
  step3 ("--frame-step", options.cones.frame_step,
         "Rigid motions compare frames t and t + this (the paper: 1, consecutive frames)")
      ->check (CLI::Range (1, 1000));
  step3 ("--compare-with-reference", options.cones.compare_with_reference,
         "Rigid motions compare every frame with the interval's reference frame instead of "
         "t with t + frame-step (beyond the paper)");
  step3 ("--noise-floor", options.cones.noise_floor,
         "Residual per vertex that is no evidence of a joint (eq. 11), fraction of the diagonal")
      ->check (CLI::Range (1e-9, 0.1));
  step3 ("--symmetric-seed", options.cones.symmetric_seed,
         "Also test the annulus after a lone non-rigid annulus backwards (beyond the paper)");
  step3 ("--min-annulus-ratio", options.cones.minimum_annulus_ratio,
         "A cone matched across intervals with fewer than this fraction of its partner's annuli was cut "
         "short by a contact: it is rejected and its partner mapped in its place (0: off, as the paper)")
      ->check (CLI::Range (0.0, 1.0));
  step3 ("--min-bend", options.cones.minimum_bend,
         "Joints whose neighbouring rigid areas turn against each other by less than this over an "
         "interval are dropped there, degrees (0: keep every joint)")
      ->check (CLI::Range (0.0, 179.0));
  step3 ("--min-fit-gain", options.cones.minimum_fit_gain,
         "Joints whose neighbouring rigid areas, fitted to the input surfaces as one rigid body, lie on "
         "them within this of how they lie apart (RMS, fraction of the bounding-box diagonal) are dropped "
         "there (0: off; beyond the paper: Step II can bend a rigid segment that the input does not)")
      ->check (CLI::Range (0.0, 1.0));
  step3 ("--coincident-joints", options.cones.coincident_joint_distance,
         "Two joints of one interval closer than this on average are one joint, at the mean of the two "
         "(fraction of the bounding-box diagonal; 0: off, as the paper; beyond the paper: overlapping cones "
         "measure one joint twice; 0.035 raises precision at a slightly higher joint error)")
      ->check (CLI::Range (0.0, 1.0));
  step3 ("--min-articulation", options.cones.minimum_articulation,
         "Joints of two bones, inside one limb or in line with their neighbours, whose bone angle varies "
         "by less than this over the sequence are removed and their bones joined, degrees (0: keep every "
         "joint; beyond the paper)")
      ->check (CLI::Range (0.0, 179.0));
  step3 ("--min-bone-length", options.cones.minimum_bone_length,
         "The two ends of a bone of the tree shorter than this on average, neither a tip, become one "
         "joint at the mean of the two (fraction of the bounding-box diagonal; 0: off, as the paper; "
         "beyond the paper: Step III cannot place two joints nearer than about an annulus)")
      ->check (CLI::Range (0.0, 1.0));
  step3 ("--split-areas", options.cones.split_areas,
         "Split a rigid area that two rigid motions explain far better than one into two rigid areas and "
         "a joint between them (beyond the paper: finds hips and shoulders inside trunk areas)");
  step3 ("--split-joint-areas", options.cones.split_joint_areas,
         "Split a non-rigid area whose two sides share no pivot into two joints and the rigid bone "
         "between them (beyond the paper: finds the second joint of a short bone, such as a quadruped's upper arm)");
  step3 ("--fit-parts-to-input", options.cones.fit_parts_to_input,
         "Place each joint by its rigid neighbours' motions fitted to the input surfaces (point-to-plane "
         "ICP) instead of to Step II's aligned frames, which let limbs slide along their axes (beyond the "
         "paper)");
  step3 ("--min-intervals", options.cones.minimum_intervals,
         "Joints (not tips) measured in fewer intervals than this are dropped, capped at the number of "
         "intervals (1: keep every joint)")
      ->check (CLI::Range (1, 1000000));
  return apps::runApp (app, argc, argv, [&] { return run (options); });
}
