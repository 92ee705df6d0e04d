// Generation speed: a 60-frame sequence of every preset at the default resolution (the target
// for the human being under 30 s on a 2-core machine), one frame's field and surface, and how
// the human's size and cost grow with the resolution.

#include <pcl/kinematics/synthetic/articulated_body_generator.h>
#include <pcl/kinematics/synthetic/body_field.h>
#include <pcl/kinematics/synthetic/body_presets.h>
#include <pcl/kinematics/synthetic/iso_surface.h>

#include <benchmark/benchmark.h>

#include <string>

namespace {

using namespace pcl::kinematics;
using namespace pcl::kinematics::synthetic;

const std::vector<std::string> kPresets = presetNames ();

void
setVertexCounters (benchmark::State& state, const SyntheticSequence& s)
{
  int fewest = s.frames[0].vertexCount (), most = fewest;
  for (int f = 0; f < s.frames.size (); ++f)
  {
    fewest = std::min (fewest, s.frames[f].vertexCount ());
    most = std::max (most, s.frames[f].vertexCount ());
  }
  state.counters["vertices_min"] = fewest;
  state.counters["vertices_max"] = most;
  state.counters["motions_drawn"] = s.motion.attempts;
}

void
BM_SixtyFrames (benchmark::State& state)
{
  const std::string preset = kPresets[static_cast<std::size_t> (state.range (0))];
  const bool contact = state.range (1) != 0;
  state.SetLabel (preset + (contact ? " with contact" : ""));
  ArticulatedBodyGenerator generator;
  generator.setPreset (preset);
  generator.setFrameCount (60);
  generator.setSeed (3);
  generator.setContact (contact);
  generator.setThreads (2);
  SyntheticSequence s;
  for (auto _ : state)
  {
    generator.generate (s);
    benchmark::DoNotOptimize (s.frames.size ());
  }
  setVertexCounters (state, s);
}
BENCHMARK (BM_SixtyFrames)
    ->ArgsProduct ({{0, 1, 2, 3}, {0, 1}})
    ->Unit (benchmark::kSecond)
    ->Iterations (1)
    ->UseRealTime ();

void
BM_HumanSixtyFramesFixedConnectivity (benchmark::State& state)
{
  ArticulatedBodyGenerator generator;
  generator.setFrameCount (60);
  generator.setSeed (3);
  generator.setFixedConnectivity (true);
  SyntheticSequence s;
  for (auto _ : state)
    generator.generate (s);
  setVertexCounters (state, s);
}
BENCHMARK (BM_HumanSixtyFramesFixedConnectivity)->Unit (benchmark::kSecond)->Iterations (1)->UseRealTime ();

void
BM_HumanResolution (benchmark::State& state)
{
  ArticulatedBodyGenerator generator;
  generator.setFrameCount (10);
  generator.setSeed (3);
  generator.setResolution (static_cast<int> (state.range (0)));
  SyntheticSequence s;
  for (auto _ : state)
    generator.generate (s);
  setVertexCounters (state, s);
}
BENCHMARK (BM_HumanResolution)->Arg (64)->Arg (100)->Arg (150)->Arg (200)->Unit (benchmark::kMillisecond)->UseRealTime ();

/** One frame on one thread: sampling the smooth-union field, then flying edges. */
void
BM_HumanFrameFieldAndSurface (benchmark::State& state)
{
  const BodyModel body = makeHumanBody ();
  const PosedBody rest = poseBody (body, restPose (body));
  const BodyField field (body, rest);
  const double cell = field.bounds ().sizes ().maxCoeff () / ArticulatedBodyGenerator::kDefaultResolution;
  const double band = std::max (3.0 * cell, 6.0 * body.blend);
  int vertices = 0;
  for (auto _ : state)
  {
    ScalarGrid grid = makeLatticeGrid (field.bounds (), cell, 2, static_cast<float> (band));
    field.sample (grid, band);
    const TriangleMesh mesh = extractIsoSurface (grid);
    vertices = mesh.vertexCount ();
  }
  state.counters["vertices"] = vertices;
}
BENCHMARK (BM_HumanFrameFieldAndSurface)->Unit (benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN ();
