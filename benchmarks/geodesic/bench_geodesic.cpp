// Speed and accuracy of the geodesic module on a real frame (crane, 10,002 vertices) and on
// its 4x midpoint subdivision (40,002 vertices). Accuracy figures are printed as counters:
//   ./build/benchmarks/bench_geodesic --benchmark_counters_tabular=true
#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/geodesic/mu_function.h>
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>

using namespace pcl::kinematics;

namespace {

/** Splits every triangle into four at its edge midpoints. */
TriangleMesh
subdivideAtMidpoints (const TriangleMesh& mesh)
{
  const Edges& edges = mesh.topology ().edges ();
  const int n = mesh.vertexCount ();
  Vertices vertices (n + edges.rows (), 3);
  vertices.topRows (n) = mesh.vertices ();
  std::map<std::pair<int, int>, int> midpoint;
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
  {
    vertices.row (n + e) = 0.5 * (mesh.vertices ().row (edges (e, 0)) + mesh.vertices ().row (edges (e, 1)));
    midpoint[{edges (e, 0), edges (e, 1)}] = static_cast<int> (n + e);
  }
  auto mid = [&] (int a, int b) { return midpoint.at ({std::min (a, b), std::max (a, b)}); };
  const std::vector<int>& valid = mesh.topology ().validFaces ();
  Faces faces (4 * valid.size (), 3);
  int row = 0;
  for (int f : valid)
  {
    const int a = mesh.faces () (f, 0), b = mesh.faces () (f, 1), c = mesh.faces () (f, 2);
    const int ab = mid (a, b), bc = mid (b, c), ca = mid (c, a);
    faces.row (row++) << a, ab, ca;
    faces.row (row++) << b, bc, ab;
    faces.row (row++) << c, ca, bc;
    faces.row (row++) << ab, bc, ca;
  }
  return TriangleMesh (vertices, faces);
}

/** The first crane frame, or a 10,242-vertex sphere when the shared data is absent. */
const TriangleMesh&
frame10k ()
{
  static const TriangleMesh mesh = [] {
    const std::filesystem::path crane = std::filesystem::path (PCL_KINEMATICS_DATA_DIR) / "crane" / "mesh_0000.obj";
    return std::filesystem::exists (crane) ? io::loadMesh (crane.string ()) : synthetic::makeIcosphere (1.0, 5);
  }();
  return mesh;
}

const TriangleMesh&
frame40k ()
{
  static const TriangleMesh mesh = subdivideAtMidpoints (frame10k ());
  return mesh;
}

const TriangleMesh&
meshOfSize (int64_t size)
{
  return size == 10 ? frame10k () : frame40k ();
}

void
BM_SingleSource (benchmark::State& state)
{
  const auto method = static_cast<GeodesicMethod> (state.range (0));
  GeodesicDistance geodesic (frame10k (), method);
  Eigen::VectorXd distances;
  int source = 0;
  for (auto _ : state)
  {
    geodesic.compute (source, distances);
    source = (source + 997) % frame10k ().vertexCount ();
    benchmark::DoNotOptimize (distances.data ());
  }
  state.counters["vertices"] = frame10k ().vertexCount ();
  state.SetLabel (method == GeodesicMethod::Dijkstra ? "dijkstra" : "fast_marching");
}
BENCHMARK (BM_SingleSource)->Arg (0)->Arg (1)->Unit (benchmark::kMillisecond);

/** Exact mu for the reference, once per mesh and method. */
const Eigen::VectorXd&
exactMu (int64_t size, GeodesicMethod method)
{
  static std::map<std::pair<int64_t, int>, Eigen::VectorXd> cache;
  auto key = std::make_pair (size, static_cast<int> (method));
  auto it = cache.find (key);
  if (it == cache.end ())
  {
    MuFunction mu_function;
    mu_function.setInputMesh (meshOfSize (size));
    mu_function.setMethod (MuMethod::Exact);
    mu_function.setGeodesicMethod (method);
    Eigen::VectorXd mu;
    mu_function.compute (mu);
    it = cache.emplace (key, mu).first;
  }
  return it->second;
}

void
BM_SampledMu (benchmark::State& state)
{
  const TriangleMesh& mesh = meshOfSize (state.range (0));
  const auto method = static_cast<GeodesicMethod> (state.range (2));
  MuFunction mu_function;
  mu_function.setInputMesh (mesh);
  mu_function.setSampleCount (static_cast<int> (state.range (1)));
  mu_function.setGeodesicMethod (method);
  Eigen::VectorXd mu;
  for (auto _ : state)
  {
    mu_function.compute (mu);
    benchmark::DoNotOptimize (mu.data ());
  }
  state.counters["vertices"] = mesh.vertexCount ();
  if (state.range (0) == 10)  // the exact reference at 40k costs minutes: measured at 10k only
  {
    const Eigen::VectorXd& exact = exactMu (10, method);
    state.counters["mean_rel_err_%"] = 100.0 * ((mu - exact).cwiseAbs ().array () / exact.array ()).mean ();
  }
  state.SetLabel (method == GeodesicMethod::Dijkstra ? "dijkstra" : "fast_marching");
}
BENCHMARK (BM_SampledMu)
    ->Args ({10, 32, 0})->Args ({10, 64, 0})->Args ({10, 128, 0})->Args ({10, 64, 1})
    ->Args ({40, 32, 0})->Args ({40, 64, 0})->Args ({40, 64, 1})
    ->Unit (benchmark::kMillisecond);

void
BM_ExactMu (benchmark::State& state)
{
  const auto method = static_cast<GeodesicMethod> (state.range (0));
  MuFunction mu_function;
  mu_function.setInputMesh (frame10k ());
  mu_function.setMethod (MuMethod::Exact);
  mu_function.setGeodesicMethod (method);
  mu_function.setThreads (static_cast<int> (state.range (1)));
  Eigen::VectorXd mu;
  for (auto _ : state)
  {
    mu_function.compute (mu);
    benchmark::DoNotOptimize (mu.data ());
  }
  state.counters["vertices"] = frame10k ().vertexCount ();
  state.counters["threads"] = static_cast<double> (state.range (1));
  state.SetLabel (method == GeodesicMethod::Dijkstra ? "dijkstra" : "fast_marching");
}
BENCHMARK (BM_ExactMu)->Args ({0, 1})->Args ({0, 2})->Args ({1, 2})->Iterations (1)->Unit (benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN ();
