// kinematic_rig: a rigged model's poses as a sequence with its ground truth. Reads a libigl rig
// (a TGF skeleton, posed meshes each with the .Tmat bone transforms beside it, optionally the
// rest mesh) and writes DIR/frame_0000.ply, ... and DIR/ground_truth.json
// (../shared/spec/skeleton-json.md), so that kinematic_estimate's result on DIR can be scored
// with kinematic_eval against the rig.

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/rig_io.h>
#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/io/skeleton_io.h>

#include <app_main.h>
#include <progress_bar.h>
#include <sequence_output.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace kin = pcl::kinematics;
namespace fs = std::filesystem;

namespace {

struct Options
{
  std::string skeleton;
  std::string rest;
  std::vector<std::string> poses;
  std::string output;
  bool quiet = false;
};

/** One frame to write: its mesh file and its bone transforms file (empty for the rest pose). */
struct FrameSource
{
  std::string mesh;
  std::string transforms;
};

std::vector<FrameSource>
frameSources (const Options& options)
{
  std::vector<FrameSource> frames;
  if (!options.rest.empty ())
    frames.push_back ({options.rest, {}});
  for (const std::string& spec : options.poses)
    for (const std::string& mesh : kin::io::listSequenceFiles (spec))
    {
      const std::string transforms = fs::path (mesh).replace_extension (".Tmat").string ();
      if (!fs::is_regular_file (transforms))
        throw kin::KinematicsException ("no bone transforms '" + transforms + "' beside the pose", mesh);
      frames.push_back ({mesh, transforms});
    }
  return frames;
}

int
run (const Options& options)
{
  const fs::path dir (options.output);
  if (fs::exists (dir) && !fs::is_directory (dir))
    throw kin::KinematicsException ("the output '" + options.output + "' exists and is not a directory");
  kin::apps::ProgressBar bar (!options.quiet);
  const kin::ProgressCallback progress = bar.callback ();

  // Everything is read and checked before anything is written: bad input leaves no files.
  const kin::io::Rig rig = kin::io::readTgf (options.skeleton);
  const std::vector<FrameSource> sources = frameSources (options);
  const int frames = static_cast<int> (sources.size ());
  std::vector<kin::TriangleMesh> meshes;
  std::vector<std::vector<kin::io::BoneTransform>> poses;
  for (int f = 0; f < frames; ++f)
  {
    try
    {
      meshes.push_back (kin::io::loadMesh (sources[f].mesh));
    }
    catch (const kin::KinematicsException& e)
    {
      throw e.withContext (sources[f].mesh, f);
    }
    if (meshes[f].vertexCount () != meshes[0].vertexCount ())
      throw kin::KinematicsException ("has " + std::to_string (meshes[f].vertexCount ()) + " vertices, frame 0 has "
                                          + std::to_string (meshes[0].vertexCount ()) + ": not a pose of the same mesh",
                                      sources[f].mesh, f);
    poses.push_back (sources[f].transforms.empty ()
                         ? std::vector<kin::io::BoneTransform> ()
                         : kin::io::readBoneTransforms (sources[f].transforms, static_cast<int> (rig.bones.size ())));
    kin::reportProgress (progress, "read", static_cast<std::size_t> (f + 1), static_cast<std::size_t> (frames));
  }
  kin::Skeleton truth = kin::io::posedRigSkeleton (rig, poses, options.skeleton);
  truth.bbox_diagonal = meshes[0].boundingBoxDiagonal ();

  fs::create_directories (dir);
  kin::apps::removeEarlierSequence (dir);
  for (int f = 0; f < frames; ++f)
  {
    kin::io::saveMesh ((dir / kin::apps::sequenceFrameName (f)).string (), meshes[f]);
    kin::reportProgress (progress, "write", static_cast<std::size_t> (f + 1), static_cast<std::size_t> (frames));
  }
  // The ground truth last: its presence says that the frames beside it are complete.
  kin::io::writeSkeleton ((dir / "ground_truth.json").string (), truth);
  bar.finish ();
  if (!options.quiet)
    std::fprintf (stderr, "kinematic_rig: %d frames (%d vertices) and ground_truth.json (%d joints) in %s\n", frames,
                  meshes[0].vertexCount (), truth.jointCount (), dir.string ().c_str ());
  return 0;
}

}  // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Writes the poses of a rigged model as a sequence folder with its ground truth: DIR/frame_0000.ply, "
               "... (binary PLY) and DIR/ground_truth.json (skeleton-json.md), the rig's joints carried by each "
               "pose's bone transforms. Score kinematic_estimate's result on DIR with kinematic_eval. The rig is "
               "libigl's: a TGF skeleton, and beside every posed mesh X.obj its bone transforms X.Tmat (4 x 3 per "
               "bone, posed point = [rest point 1] * T). Frames: the rest mesh if given, then the poses in the order "
               "of the --poses options, each ordered by the number in its file names. Frame files and a ground "
               "truth of an earlier run in DIR are replaced.",
               "kinematic_rig"};
  Options options;
  app.add_option ("--skeleton", options.skeleton, "the rig's TGF skeleton (joints, '#', bones)")->required ();
  app.add_option ("--rest", options.rest, "the rest-pose mesh, written as frame 0 with the TGF's joint positions");
  app.add_option ("--poses", options.poses,
                  "posed meshes: a directory, a glob or a file, each mesh with its .Tmat beside it (repeatable)")
      ->required ();
  app.add_option ("--output", options.output, "output directory (created if missing)")->required ();
  app.add_flag ("--quiet", options.quiet, "no progress and no summary on stderr");
  // Bad options or input: one line on stderr and exit code 2 (app_support).
  return kin::apps::runApp (app, argc, argv, [&options] { return run (options); });
}
