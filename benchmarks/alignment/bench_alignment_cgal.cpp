// ARAP side by side with CGAL's Surface_mesh_deformation (ORIGINAL_ARAP, its default
// cotangent weights and SparseLU solver) on the same mesh, handles and iteration count.
// CGAL is GPL: this comparison is a separate benchmark program and nothing of CGAL is linked
// into the library. Built only when find_package(CGAL) succeeds (Debian libcgal-dev).
//
//   build/benchmarks/bench_alignment_cgal
//
// Scenario: the top 5% of the mesh (along its longest axis) is rotated by 30 degrees and
// shifted, the bottom 5% stays, the rest is free. CGAL keeps handles exactly (hard
// constraints); ArapDeformation gets them as soft constraints with lambda = 1e6, which is
// hard for all practical purposes. The counters compare the two results.

#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/alignment/arap_deformation.h>
#include <pcl/kinematics/synthetic/primitives.h>

#include <benchmark/benchmark.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>

#include <Eigen/Geometry>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace pcl::kinematics;

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using CgalDeformation
    = CGAL::Surface_mesh_deformation<CgalMesh, CGAL::Default, CGAL::Default, CGAL::ORIGINAL_ARAP>;
constexpr int kIterations = 10;

/** A crane frame, or null where the shared data is absent. */
TriangleMesh::ConstPtr
readObj (const std::filesystem::path& file)
{
  if (!std::filesystem::exists (file))
    return nullptr;
  return std::make_shared<TriangleMesh> (io::loadMesh (file.string ()));
}

struct Scenario
{
  TriangleMesh::ConstPtr mesh;
  std::vector<int> handles;  // moved ones first, then fixed ones
  Vertices targets;
  std::string name;
};

/** 0: icosphere of 10,242 vertices; 1: the first crane frame (when the data is present). */
const Scenario*
scenario (int which)
{
  static std::map<int, std::unique_ptr<Scenario>> cache;
  auto it = cache.find (which);
  if (it != cache.end ())
    return it->second.get ();
  auto s = std::make_unique<Scenario> ();
  if (which == 0)
  {
    s->mesh = std::make_shared<TriangleMesh> (synthetic::makeIcosphere (1.0, 5));
    s->name = "icosphere5";
  }
  else
  {
    const char* env = std::getenv ("PCL_KINEMATICS_DATA_DIR");
    s->mesh = readObj (std::filesystem::path (env ? env : PCL_KINEMATICS_DATA_DIR) / "crane"
                       / "mesh_0000.obj");
    s->name = "crane0";
  }
  if (!s->mesh)
    return (cache[which] = nullptr).get ();
  const Vertices& p = s->mesh->vertices ();
  const Eigen::RowVector3d extent = p.colwise ().maxCoeff () - p.colwise ().minCoeff ();
  Eigen::Index axis = 0;
  extent.maxCoeff (&axis);
  const double low = p.col (axis).minCoeff (), high = p.col (axis).maxCoeff ();
  std::vector<int> moved, fixed;
  for (int v = 0; v < s->mesh->vertexCount (); ++v)
  {
    const double t = (p (v, axis) - low) / (high - low);
    if (t > 0.95)
      moved.push_back (v);
    else if (t < 0.05)
      fixed.push_back (v);
  }
  Eigen::RowVector3d centre = Eigen::RowVector3d::Zero ();
  for (const int v : moved)
    centre += p.row (v) / static_cast<double> (moved.size ());
  const Eigen::Vector3d across = Eigen::Vector3d::Unit ((axis + 1) % 3);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd (M_PI / 6.0, across).toRotationMatrix ();
  const Eigen::RowVector3d shift = 0.1 * extent.norm () * across.transpose ();
  s->handles = moved;
  s->handles.insert (s->handles.end (), fixed.begin (), fixed.end ());
  s->targets.resize (static_cast<Eigen::Index> (s->handles.size ()), 3);
  for (std::size_t k = 0; k < s->handles.size (); ++k)
  {
    const Eigen::RowVector3d q = p.row (s->handles[k]);
    s->targets.row (static_cast<Eigen::Index> (k))
        = k < moved.size ()
              ? Eigen::RowVector3d ((q - centre) * rotation.transpose () + centre + shift)
              : q;
  }
  return (cache[which] = std::move (s)).get ();
}

CgalMesh
toCgal (const TriangleMesh& mesh)
{
  CgalMesh out;
  std::vector<CgalMesh::Vertex_index> vertex;
  for (int v = 0; v < mesh.vertexCount (); ++v)
    vertex.push_back (out.add_vertex (Kernel::Point_3 (
        mesh.vertices () (v, 0), mesh.vertices () (v, 1), mesh.vertices () (v, 2))));
  for (int f = 0; f < mesh.faceCount (); ++f)
    out.add_face (vertex[mesh.faces () (f, 0)], vertex[mesh.faces () (f, 1)],
                  vertex[mesh.faces () (f, 2)]);
  return out;
}

Vertices
fromCgal (const CgalMesh& mesh)
{
  Vertices out (static_cast<Eigen::Index> (mesh.number_of_vertices ()), 3);
  for (const auto v : mesh.vertices ())
  {
    const auto& q = mesh.point (v);
    out.row (static_cast<Eigen::Index> (v.idx ())) = Eigen::RowVector3d (q.x (), q.y (), q.z ());
  }
  return out;
}

/** The ARAP energy without any constraint term, with ArapDeformation's weights. */
double
arapEnergy (const TriangleMesh::ConstPtr& mesh, const Vertices& positions)
{
  ArapDeformation arap;
  arap.setInputMesh (mesh);
  return arap.computeEnergy (positions, Vertices (0, 3));
}

void
setCounters (benchmark::State& state, const Scenario& s, const Vertices& result)
{
  state.counters["vertices"] = s.mesh->vertexCount ();
  state.counters["handles"] = static_cast<double> (s.handles.size ());
  state.counters["arap_energy"] = arapEnergy (s.mesh, result);
  double handle_error = 0.0;
  for (std::size_t k = 0; k < s.handles.size (); ++k)
    handle_error = std::max (
        handle_error,
        (result.row (s.handles[k]) - s.targets.row (static_cast<Eigen::Index> (k))).norm ());
  state.counters["handle_err_%diag"] = 100.0 * handle_error / s.mesh->boundingBoxDiagonal ();
  state.SetLabel (s.name + ", " + std::to_string (kIterations) + " iterations");
}

/** ArapDeformation::factorize (weights, half-edge data, LDL^T). */
void
BM_OursPreprocess (benchmark::State& state)
{
  const Scenario* s = scenario (static_cast<int> (state.range (0)));
  if (!s)
  {
    state.SkipWithError ("crane data not found");
    return;
  }
  for (auto _ : state)
  {
    ArapDeformation arap;
    arap.setInputMesh (s->mesh);
    arap.setConstraintVertices (s->handles);
    arap.setConstraintWeight (1e6);
    arap.factorize ();
  }
}
BENCHMARK (BM_OursPreprocess)->Arg (0)->Arg (1)->Unit (benchmark::kMillisecond);

/** CGAL's preprocess () (weights, matrix, SparseLU factorisation). */
void
BM_CgalPreprocess (benchmark::State& state)
{
  const Scenario* s = scenario (static_cast<int> (state.range (0)));
  if (!s)
  {
    state.SkipWithError ("crane data not found");
    return;
  }
  CgalMesh mesh = toCgal (*s->mesh);
  for (auto _ : state)
  {
    CgalDeformation deformation (mesh);
    deformation.insert_roi_vertices (mesh.vertices ().begin (), mesh.vertices ().end ());
    for (const int v : s->handles)
      deformation.insert_control_vertex (CgalMesh::Vertex_index (v));
    benchmark::DoNotOptimize (deformation.preprocess ());
  }
}
BENCHMARK (BM_CgalPreprocess)->Arg (0)->Arg (1)->Unit (benchmark::kMillisecond);

/** ArapDeformation::deform, 10 iterations, factorisation reused. */
void
BM_OursDeform (benchmark::State& state)
{
  const Scenario* s = scenario (static_cast<int> (state.range (0)));
  if (!s)
  {
    state.SkipWithError ("crane data not found");
    return;
  }
  ArapDeformation arap;
  arap.setInputMesh (s->mesh);
  arap.setConstraintVertices (s->handles);
  arap.setConstraintWeight (1e6);
  arap.setIterations (kIterations);
  arap.factorize ();
  Vertices result;
  for (auto _ : state)
  {
    arap.deform (s->targets, result);
    benchmark::DoNotOptimize (result.data ());
  }
  setCounters (state, *s, result);
}
BENCHMARK (BM_OursDeform)->Arg (0)->Arg (1)->Unit (benchmark::kMillisecond);

/** CGAL's deform (10 iterations, tolerance 0 so that all run), factorisation reused; each
  * run starts from the rest shape like ours (reset () is timed too, it only copies points).
  */
void
BM_CgalDeform (benchmark::State& state)
{
  const Scenario* s = scenario (static_cast<int> (state.range (0)));
  if (!s)
  {
    state.SkipWithError ("crane data not found");
    return;
  }
  CgalMesh mesh = toCgal (*s->mesh);
  CgalDeformation deformation (mesh);
  deformation.insert_roi_vertices (mesh.vertices ().begin (), mesh.vertices ().end ());
  for (const int v : s->handles)
    deformation.insert_control_vertex (CgalMesh::Vertex_index (v));
  if (!deformation.preprocess ())
  {
    state.SkipWithError ("CGAL preprocess failed");
    return;
  }
  for (auto _ : state)
  {
    deformation.reset ();
    for (std::size_t k = 0; k < s->handles.size (); ++k)
    {
      const Eigen::RowVector3d t = s->targets.row (static_cast<Eigen::Index> (k));
      deformation.set_target_position (CgalMesh::Vertex_index (s->handles[k]),
                                       Kernel::Point_3 (t[0], t[1], t[2]));
    }
    deformation.deform (kIterations, 0.0);
  }
  const Vertices result = fromCgal (mesh);
  setCounters (state, *s, result);
  // How far the two implementations' results are apart.
  ArapDeformation arap;
  arap.setInputMesh (s->mesh);
  arap.setConstraintVertices (s->handles);
  arap.setConstraintWeight (1e6);
  arap.setIterations (kIterations);
  Vertices ours;
  arap.deform (s->targets, ours);
  state.counters["vs_ours_max_%diag"] =
      100.0 * (ours - result).rowwise ().norm ().maxCoeff () / s->mesh->boundingBoxDiagonal ();
  state.counters["vs_ours_mean_%diag"] =
      100.0 * (ours - result).rowwise ().norm ().mean () / s->mesh->boundingBoxDiagonal ();
}
BENCHMARK (BM_CgalDeform)->Arg (0)->Arg (1)->Unit (benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN ();
