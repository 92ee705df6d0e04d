// kinematic_synth: an articulated test body moving over a sequence of frames, written as one
// binary PLY per frame (vertex property `int label` = the nearest limb) or, with --point-cloud,
// one PCD cloud of points drawn on the surface, and the ground truth
// DIR/ground_truth.json (../shared/spec/skeleton-json.md).

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/point_cloud_io.h>
#include <pcl/kinematics/io/skeleton_io.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/synthetic/body_presets.h>
#include <pcl/kinematics/synthetic/surface_sampling.h>

#include <app_main.h>
#include <progress_bar.h>
#include <sequence_output.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace kin = pcl::kinematics;
namespace synth = pcl::kinematics::synthetic;
namespace fs = std::filesystem;

namespace {

struct Options
{
  std::string preset = "human";
  int frames = 60;
  std::uint64_t seed = 0;
  bool contact = false;
  double noise = 0.0;
  bool fixed_connectivity = false;
  int resolution = synth::ArticulatedBodyGenerator::kDefaultResolution;
  double variation = 0.05;
  int threads = 2;
  int point_cloud = 0;
  std::string output;
  bool quiet = false;
};

std::string
joined (const std::vector<int>& values)
{
  std::string text;
  for (int value : values)
    text += (text.empty () ? "" : ", ") + std::to_string (value);
  return text.empty () ? "none" : text;
}

int
run (const Options& options)
{
  const auto start = std::chrono::steady_clock::now ();
  const fs::path dir (options.output);
  if (fs::exists (dir) && !fs::is_directory (dir))
    throw kin::KinematicsException ("the output '" + options.output + "' exists and is not a directory");
  kin::apps::ProgressBar bar (!options.quiet);

  synth::ArticulatedBodyGenerator generator;
  generator.setPreset (options.preset);
  generator.setFrameCount (options.frames);
  generator.setSeed (options.seed);
  generator.setContact (options.contact);
  generator.setNoise (options.noise);
  generator.setFixedConnectivity (options.fixed_connectivity);
  generator.setResolution (options.resolution);
  generator.setProportionVariation (options.variation);
  generator.setThreads (options.threads);
  generator.setProgressCallback (bar.callback ());
  // Everything is generated before anything is written: bad settings leave no files behind.
  synth::SyntheticSequence sequence;
  generator.generate (sequence);

  fs::create_directories (dir);
  kin::apps::removeEarlierSequence (dir);
  const kin::ProgressCallback progress = bar.callback ();
  const int frames = sequence.frames.size ();
  int fewest = sequence.frames[0].vertexCount (), most = fewest;
  for (int f = 0; f < frames; ++f)
  {
    if (options.point_cloud > 0)
    {
      // Each frame its own draw: a capture's points have no relation from frame to frame.
      const std::uint64_t frame_seed = options.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t> (f);
      kin::io::savePointCloud ((dir / kin::apps::sequenceFrameName (f, "pcd")).string (),
                               synth::sampleSurfacePoints (sequence.frames[f], options.point_cloud, frame_seed));
    }
    else
    {
      kin::io::MeshAttributes attributes;
      attributes.labels = sequence.labels[f];
      kin::io::saveMesh ((dir / kin::apps::sequenceFrameName (f)).string (), sequence.frames[f], attributes);
    }
    fewest = std::min (fewest, sequence.frames[f].vertexCount ());
    most = std::max (most, sequence.frames[f].vertexCount ());
    kin::reportProgress (progress, "write", static_cast<std::size_t> (f + 1), static_cast<std::size_t> (frames));
  }
  // The ground truth last: its presence says that the frames beside it are complete.
  kin::io::writeSkeleton ((dir / "ground_truth.json").string (), sequence.ground_truth);
  bar.finish ();

  if (!options.quiet)
  {
    const double seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    const kin::Skeleton& gt = sequence.ground_truth;
    int articulated = 0;
    for (bool flag : gt.articulated)
      articulated += flag;
    const std::string what = options.point_cloud > 0
                                 ? "clouds of " + std::to_string (options.point_cloud) + " points drawn on surfaces of " +
                                       std::to_string (fewest) + " to " + std::to_string (most) + " vertices"
                                 : std::to_string (fewest) + " to " + std::to_string (most) + " vertices";
    std::fprintf (stderr,
                  "kinematic_synth: %d frames of '%s' (%s) and ground_truth.json in %s: "
                  "%d joints (%d bending), topology changes at %s%s; %.1f s\n",
                  frames, sequence.body.name.c_str (), what.c_str (), dir.string ().c_str (), gt.jointCount (),
                  articulated, joined (gt.topology_changes).c_str (),
                  sequence.motion.contact
                      ? (", contact '" + sequence.body.contacts[sequence.motion.contact->target].name + "' in frames " +
                         std::to_string (sequence.motion.contact->hold_begin) + "-" +
                         std::to_string (sequence.motion.contact->hold_end))
                            .c_str ()
                      : "",
                  seconds);
  }
  return 0;
}

}  // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Generates an articulated body moving over a sequence of frames, as surfaces with varying "
               "vertex counts, connectivity and (with --contact) topology, and its ground-truth kinematic "
               "structure. Writes DIR/frame_0000.ply, ... (binary PLY, vertex property 'int label' = the "
               "nearest limb, bone index = joint index - 1) and DIR/ground_truth.json "
               "(skeleton-json.md). Frame files and a ground truth of an earlier run in DIR are replaced.",
               "kinematic_synth"};
  Options options;
  const std::vector<std::string> presets = synth::presetNames ();
  std::string preset_list;
  for (const std::string& name : presets)
    preset_list += (preset_list.empty () ? "" : ", ") + name;
  app.add_option ("--preset", options.preset, "body: " + preset_list)
      ->check (CLI::IsMember (presets))
      ->capture_default_str ();
  app.add_option ("--frames", options.frames, "number of frames (>= 1; >= 8 with --contact)")
      ->check (CLI::Range (1, 1000000))
      ->capture_default_str ();
  app.add_option ("--seed", options.seed, "seed of proportions, motion, contact and noise")->capture_default_str ();
  app.add_flag ("--contact", options.contact,
                "a limb touches another part for a span of frames (a hand on the hip or head for the "
                "human): the surface gains a handle and loses it again");
  app.add_option ("--noise", options.noise,
                  "Gaussian noise along the normals, standard deviation as a fraction of the first "
                  "frame's bounding-box diagonal, in [0, 1]")
      ->check (CLI::Range (0.0, 1.0))
      ->capture_default_str ();
  app.add_flag ("--fixed-connectivity", options.fixed_connectivity,
                "skin one rest-pose surface to every frame (same vertices and faces, correspondence "
                "known) instead of extracting a new surface per frame");
  app.add_option ("--resolution", options.resolution,
                  "grid cells along the longest side of the rest pose's bounding box (about 8,000 "
                  "vertices per frame for the human at 100)")
      ->check (CLI::Range (8, 2000))
      ->capture_default_str ();
  app.add_option ("--variation", options.variation, "seeded variation of limb lengths and radii, a fraction in [0, 0.2]")
      ->check (CLI::Range (0.0, 0.2))
      ->capture_default_str ();
  app.add_option ("--threads", options.threads, "threads that extract surfaces (results do not depend on it)")
      ->check (CLI::Range (1, 256))
      ->capture_default_str ();
  app.add_option ("--point-cloud", options.point_cloud,
                  "write each frame as a point cloud of N points drawn uniformly over the surface, "
                  "without normals (DIR/frame_0000.pcd, ...), as a depth camera or multi-view rig gives them")
      ->check (CLI::PositiveNumber);
  app.add_option ("--output", options.output, "output directory (created if missing)")->required ();
  app.add_flag ("--quiet", options.quiet, "no progress and no summary on stderr");
  // Bad options or input: one line on stderr and exit code 2 (app_support).
  return kin::apps::runApp (app, argc, argv, [&options] { return run (options); });
}
