// kinematic_view: one picture of a mesh (optionally coloured by its PLY `label` property), a
// second mesh semi-transparent over it and a skeleton frame, rendered off screen to PNG.

#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/skeleton_io.h>
#include <pcl/kinematics/visualization/scene_renderer.h>

#include <app_main.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace kin = pcl::kinematics;
namespace viz = pcl::kinematics::visualization;
namespace fs = std::filesystem;

namespace {

struct Options
{
  std::string mesh;
  std::string over;
  std::string skeleton;
  int frame = -1;
  bool labels = false;
  std::string output;
  std::string size = "800x600";
  std::vector<double> view = {0.0, 0.0, -1.0};
  std::vector<double> up = {0.0, 1.0, 0.0};
  double opacity = 1.0;
  double over_opacity = 0.45;
  double zoom = 1.0;
};

/** The mesh colour without --labels and the colour of --over: far apart, the base light. */
const Eigen::Vector3d kMeshColor (0.72, 0.76, 0.86);
const Eigen::Vector3d kOverColor (1.00, 0.50, 0.10);

std::pair<int, int>
parseSize (const std::string& text)
{
  static const std::regex pattern ("([0-9]{1,5})[xX]([0-9]{1,5})");
  std::smatch match;
  if (!std::regex_match (text, match, pattern))
    throw kin::KinematicsException ("--size '" + text + "' is not WIDTHxHEIGHT, e.g. 800x600");
  return {std::stoi (match[1]), std::stoi (match[2])};
}

Eigen::Vector3d
toVector (const std::vector<double>& values)
{
  return Eigen::Vector3d (values[0], values[1], values[2]);
}

bool
endsWithPng (const std::string& path)
{
  std::string extension = fs::path (path).extension ().string ();
  std::transform (extension.begin (), extension.end (), extension.begin (),
                  [] (unsigned char c) { return static_cast<char> (std::tolower (c)); });
  return extension == ".png";
}

int
run (const Options& options)
{
  // Every check and every file read comes before rendering: bad input writes nothing.
  const auto [width, height] = parseSize (options.size);
  if (!endsWithPng (options.output))
    throw kin::KinematicsException ("--output '" + options.output + "' must end in .png");
  if (options.frame >= 0 && options.skeleton.empty ())
    throw kin::KinematicsException ("--frame needs --skeleton");

  viz::SceneRenderer renderer;
  renderer.setCamera (toVector (options.view), toVector (options.up));
  renderer.setZoom (options.zoom);

  kin::io::MeshAttributes attributes;
  const kin::TriangleMesh mesh = kin::io::loadMesh (options.mesh, options.labels ? &attributes : nullptr);
  if (options.labels)
  {
    if (attributes.labels.empty ())
      throw kin::KinematicsException ("--labels: the mesh has no vertex property 'label'", options.mesh);
    renderer.addLabeledMesh (mesh, attributes.labels, options.opacity);
  }
  else
    renderer.addMesh (mesh, kMeshColor, options.opacity);

  if (!options.over.empty ())
    renderer.addMesh (kin::io::loadMesh (options.over), kOverColor, options.over_opacity);

  if (!options.skeleton.empty ())
  {
    const kin::Skeleton skeleton = kin::io::readSkeleton (options.skeleton);
    const int frame = std::max (options.frame, 0);
    try
    {
      renderer.addSkeleton (skeleton, frame);
    }
    catch (const kin::KinematicsException& e)
    {
      throw e.withContext (options.skeleton, frame);
    }
  }

  renderer.renderToPng (options.output, width, height);
  return 0;
}

}  // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Renders one mesh (coloured by its PLY 'label' property with --labels), optionally a second "
               "mesh semi-transparent over it and one frame of a skeleton (joints as spheres, bones as "
               "tubes), off screen to a PNG file. The camera frames everything automatically. Needs an "
               "OpenGL context: with an X11-only VTK an X server, e.g. 'xvfb-run kinematic_view ...'.",
               "kinematic_view"};
  Options options;
  app.add_option ("--mesh", options.mesh, "the mesh (PLY, OBJ, OFF, STL)")->required ();
  app.add_option ("--over", options.over, "a second mesh drawn semi-transparent (orange) over the first");
  app.add_option ("--skeleton", options.skeleton, "a skeleton.json (estimate or ground truth) to draw");
  app.add_option ("--frame", options.frame, "the skeleton frame to draw (default 0)")
      ->check (CLI::NonNegativeNumber);
  app.add_flag ("--labels", options.labels,
                "colour the mesh by its PLY vertex property 'label' (one colour per label, -1 grey)");
  app.add_option ("--output", options.output, "the PNG file to write (whole or not at all)")->required ();
  app.add_option ("--size", options.size, "picture size WIDTHxHEIGHT in pixels, 16 to 8192 each")
      ->capture_default_str ();
  app.add_option ("--view", options.view, "direction the camera looks along: x y z")
      ->expected (3)
      ->delimiter (',')
      ->capture_default_str ();
  app.add_option ("--up", options.up, "up direction on screen: x y z")
      ->expected (3)
      ->delimiter (',')
      ->capture_default_str ();
  app.add_option ("--opacity", options.opacity, "opacity of --mesh in (0, 1] (lower it to see a skeleton inside)")
      ->check (CLI::Range (0.01, 1.0))
      ->capture_default_str ();
  app.add_option ("--over-opacity", options.over_opacity, "opacity of --over in (0, 1]")
      ->check (CLI::Range (0.01, 1.0))
      ->capture_default_str ();
  app.add_option ("--zoom", options.zoom, "zoom after automatic framing (> 1 moves closer)")
      ->check (CLI::Range (0.05, 50.0))
      ->capture_default_str ();
  // Bad options or input: one line on stderr and exit code 2 (app_support).
  return kin::apps::runApp (app, argc, argv, [&options] { return run (options); });
}
