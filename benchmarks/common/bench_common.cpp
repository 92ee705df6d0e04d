// Denoising before Step I (SurfaceDenoiser) at 10,242 vertices, a capture frame's size: what
// measuring one frame costs (every frame of every sequence is measured) and what one smoothing
// step costs (noisy frames get a few).

#include <pcl/kinematics/common/surface_denoiser.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace pcl::kinematics;

/** A unit icosphere of 10,242 vertices with noise along its normals of 0.3 edge lengths. */
TriangleMesh
noisySphere ()
{
  const TriangleMesh sphere = synthetic::makeIcosphere (1.0, 5);
  std::mt19937 random (5);
  std::normal_distribution<double> normal;
  return synthetic::withNormalNoise (sphere, 0.3 * sphere.edgeLengths ().mean (), [&] { return normal (random); });
}

void
BM_SurfaceRoughness (benchmark::State& state)
{
  const TriangleMesh mesh = noisySphere ();
  for (auto _ : state)
    benchmark::DoNotOptimize (surfaceRoughness (mesh));
  state.counters["vertices"] = mesh.vertexCount ();
}
BENCHMARK (BM_SurfaceRoughness)->Unit (benchmark::kMillisecond);

void
BM_TaubinSmoothingStep (benchmark::State& state)
{
  const TriangleMesh mesh = noisySphere ();
  for (auto _ : state)
    benchmark::DoNotOptimize (taubinSmoothingStep (mesh).vertexCount ());
  state.counters["vertices"] = mesh.vertexCount ();
}
BENCHMARK (BM_TaubinSmoothingStep)->Unit (benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN ();
