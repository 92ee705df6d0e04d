// Reading speed: the whole crane capture (175 frames of 10,002 vertices, the target being
// under 3 s), and one 40,962-vertex sphere in every format.

#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/pcl_conversions.h>
#include <pcl/kinematics/io/point_cloud_mesher.h>
#include <pcl/kinematics/io/sequence_io.h>
#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/synthetic/primitives.h>
#include <pcl/kinematics/synthetic/surface_sampling.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace pcl::kinematics;

fs::path
sharedDataDir ()
{
  const char* from_env = std::getenv ("PCL_KINEMATICS_DATA_DIR");
  return from_env ? fs::path (from_env) : fs::path (PCL_KINEMATICS_DATA_DIR);
}

std::uintmax_t
folderBytes (const fs::path& folder)
{
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::directory_iterator (folder))
    if (entry.is_regular_file ())
      bytes += entry.file_size ();
  return bytes;
}

void
BM_LoadCraneSequence (benchmark::State& state)
{
  const fs::path crane = sharedDataDir () / "crane";
  if (!fs::is_directory (crane))
  {
    state.SkipWithError (("the crane capture is not on this machine (looked in " + crane.string () + ")").c_str ());
    return;
  }
  int frames = 0;
  for (auto _ : state)
  {
    const MeshSequence sequence = io::loadMeshSequence (crane.string ());
    frames = sequence.size ();
    benchmark::DoNotOptimize (sequence[frames - 1].vertices ().data ());
  }
  state.counters["frames"] = frames;
  state.counters["frames_per_s"] = benchmark::Counter (static_cast<double> (frames) * state.iterations (),
                                                       benchmark::Counter::kIsRate);
  state.SetBytesProcessed (static_cast<std::int64_t> (folderBytes (crane)) * state.iterations ());
}
BENCHMARK (BM_LoadCraneSequence)->Unit (benchmark::kMillisecond)->Iterations (3)->UseRealTime ();

/** A 40,962-vertex sphere written once in every format, in a folder removed at exit. */
class SphereFiles
{
public:
  SphereFiles ()
    : folder_ (fs::temp_directory_path () / ("pcl_kinematics_bench_io_" + std::to_string (::getpid ())))
  {
    fs::create_directories (folder_);
    const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 6);
    io::saveMesh (path ("binary.ply"), sphere);
    io::saveMesh (path ("ascii.ply"), sphere, {}, true);
    io::saveMesh (path ("sphere.obj"), sphere);
    io::saveMesh (path ("sphere.off"), sphere);
    io::saveMesh (path ("binary.stl"), sphere);
    io::saveMesh (path ("ascii.stl"), sphere, {}, true);
  }

  ~SphereFiles ()
  {
    std::error_code error;
    fs::remove_all (folder_, error);
  }

  std::string
  path (const std::string& name) const
  {
    return (folder_ / name).string ();
  }

private:
  fs::path folder_;
};

const SphereFiles&
sphereFiles ()
{
  static const SphereFiles files;
  return files;
}

void
BM_LoadMesh (benchmark::State& state, const std::string& name)
{
  const std::string path = sphereFiles ().path (name);
  for (auto _ : state)
  {
    const TriangleMesh mesh = io::loadMesh (path);
    benchmark::DoNotOptimize (mesh.vertices ().data ());
  }
  state.SetBytesProcessed (static_cast<std::int64_t> (fs::file_size (path)) * state.iterations ());
}
BENCHMARK_CAPTURE (BM_LoadMesh, ply_binary, std::string ("binary.ply"))->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (BM_LoadMesh, ply_ascii, std::string ("ascii.ply"))->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (BM_LoadMesh, obj, std::string ("sphere.obj"))->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (BM_LoadMesh, off, std::string ("sphere.off"))->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (BM_LoadMesh, stl_binary, std::string ("binary.stl"))->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (BM_LoadMesh, stl_ascii, std::string ("ascii.stl"))->Unit (benchmark::kMillisecond);

/** \a count points drawn on the surface of a generated human's one frame. */
Vertices
humanCloud (int count)
{
  synthetic::ArticulatedBodyGenerator generator;
  generator.setPreset ("human");
  generator.setFrameCount (1);
  generator.setSeed (5);
  synthetic::SyntheticSequence human;
  generator.generate (human);
  return synthetic::sampleSurfacePoints (human.frames[0], count, 5);
}

/** One frame of a point-cloud capture of a generated human: range (0) points drawn on its
  * surface, meshed at Poisson depth range (1) (normals estimated and oriented, Poisson, small
  * pieces dropped). */
void
BM_MeshPointCloud (benchmark::State& state)
{
  const Vertices points = humanCloud (static_cast<int> (state.range (0)));
  io::PointCloudMesher mesher;
  mesher.setDepth (static_cast<int> (state.range (1)));
  mesher.setInputCloud (io::toPointCloud (points));
  TriangleMesh mesh;
  for (auto _ : state)
  {
    mesher.reconstruct (mesh);
    benchmark::DoNotOptimize (mesh.vertices ().data ());
  }
  state.counters["vertices"] = mesh.vertexCount ();
}
BENCHMARK (BM_MeshPointCloud)
    ->Args ({20000, 7})
    ->Args ({20000, 6})
    ->Args ({50000, 7})
    ->Args ({50000, 8})
    ->Unit (benchmark::kMillisecond)
    ->UseRealTime ();

/** PointCloudMesher::computeRoughness (what --cloud-smoothing adds to each cloud before it
  * decides) on range (0) points of the generated human. */
void
BM_CloudRoughness (benchmark::State& state)
{
  io::PointCloudMesher mesher;
  mesher.setInputCloud (io::toPointCloud (humanCloud (static_cast<int> (state.range (0)))));
  double roughness = 0.0;
  for (auto _ : state)
    benchmark::DoNotOptimize (roughness = mesher.computeRoughness ());
  state.counters["roughness"] = roughness;
}
BENCHMARK (BM_CloudRoughness)->Arg (20000)->Arg (50000)->Unit (benchmark::kMillisecond)->UseRealTime ();

}  // namespace

BENCHMARK_MAIN ();
