// Compares GeodesicDistance (Dijkstra, fast marching) with CGAL's exact polyhedral shortest
// paths (Surface_mesh_shortest_path, the oracle) and CGAL's heat method (Heat_method_3):
// mean and max relative error against the oracle, and milliseconds per source.
//
//   ./build/benchmarks/geodesic_oracle [mesh file, default ../shared/data/crane/mesh_0000.obj] [sources]
#include <pcl/kinematics/geodesic/geodesic_distance.h>
#include <pcl/kinematics/io/mesh_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = CgalMesh::Vertex_index;
using ShortestPath = CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<Kernel, CgalMesh>>;
using HeatMethod = CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<CgalMesh, CGAL::Heat_method_3::Intrinsic_Delaunay>;

namespace {

CgalMesh
toCgal (const pcl::kinematics::TriangleMesh& mesh)
{
  CgalMesh out;
  for (int v = 0; v < mesh.vertexCount (); ++v)
    out.add_vertex (Kernel::Point_3 (mesh.vertices () (v, 0), mesh.vertices () (v, 1), mesh.vertices () (v, 2)));
  for (int f : mesh.topology ().validFaces ())
    out.add_face (VertexIndex (mesh.faces () (f, 0)), VertexIndex (mesh.faces () (f, 1)), VertexIndex (mesh.faces () (f, 2)));
  return out;
}

double
millisecondsOf (const std::function<void ()>& work)
{
  const auto start = std::chrono::steady_clock::now ();
  work ();
  return std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start).count ();
}

struct Accuracy
{
  double mean = 0.0, max = 0.0, milliseconds = 0.0;
  int samples = 0;
};

void
accumulate (Accuracy& accuracy, const Eigen::VectorXd& estimate, const Eigen::VectorXd& oracle, double min_distance)
{
  for (Eigen::Index v = 0; v < oracle.size (); ++v)
  {
    if (oracle[v] < min_distance)
      continue;
    const double error = std::abs (estimate[v] - oracle[v]) / oracle[v];
    accuracy.mean += error;
    accuracy.max = std::max (accuracy.max, error);
    ++accuracy.samples;
  }
}

}  // namespace

int
main (int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string (PCL_KINEMATICS_DATA_DIR) + "/crane/mesh_0000.obj";
  const int source_count = argc > 2 ? std::stoi (argv[2]) : 5;
  const pcl::kinematics::TriangleMesh mesh = pcl::kinematics::io::loadMesh (path);
  if (mesh.topology ().componentCount () != 1)
    std::fprintf (stderr, "warning: %d components; CGAL's distances are per component too\n", mesh.topology ().componentCount ());
  CgalMesh cgal_mesh = toCgal (mesh);
  // Errors are relative, so vertices very near the source (within 2% of the size) are left out.
  const double min_distance = 0.02 * mesh.boundingBoxDiagonal ();

  pcl::kinematics::GeodesicDistance dijkstra (mesh, pcl::kinematics::GeodesicMethod::Dijkstra);
  pcl::kinematics::GeodesicDistance marching (mesh, pcl::kinematics::GeodesicMethod::FastMarching);
  std::unique_ptr<HeatMethod> heat;
  const double heat_setup = millisecondsOf ([&] { heat = std::make_unique<HeatMethod> (cgal_mesh); });
  auto heat_distance = cgal_mesh.add_property_map<VertexIndex, double> ("v:heat", 0.0).first;

  Accuracy acc_dijkstra, acc_marching, acc_heat;
  double oracle_ms = 0.0;
  for (int s = 0; s < source_count; ++s)
  {
    const int source = static_cast<int> ((static_cast<long long> (s) * 7919 + 13) % mesh.vertexCount ());
    Eigen::VectorXd oracle (mesh.vertexCount ()), estimate;
    oracle_ms += millisecondsOf ([&] {
      ShortestPath shortest_path (cgal_mesh);
      shortest_path.add_source_point (VertexIndex (source));
      shortest_path.build_sequence_tree ();
      for (int v = 0; v < mesh.vertexCount (); ++v)
        oracle[v] = shortest_path.shortest_distance_to_source_points (VertexIndex (v)).first;
    });
    acc_dijkstra.milliseconds += millisecondsOf ([&] { dijkstra.compute (source, estimate); });
    accumulate (acc_dijkstra, estimate, oracle, min_distance);
    acc_marching.milliseconds += millisecondsOf ([&] { marching.compute (source, estimate); });
    accumulate (acc_marching, estimate, oracle, min_distance);
    acc_heat.milliseconds += millisecondsOf ([&] {
      heat->clear_sources ();
      heat->add_source (VertexIndex (source));
      heat->estimate_geodesic_distances (heat_distance);
    });
    for (int v = 0; v < mesh.vertexCount (); ++v)
      estimate[v] = heat_distance[VertexIndex (v)];
    accumulate (acc_heat, estimate, oracle, min_distance);
  }
  std::printf ("mesh %s: %d vertices, %d sources\n", path.c_str (), mesh.vertexCount (), source_count);
  std::printf ("%-28s %12s %14s %14s\n", "method", "ms/source", "mean rel err", "max rel err");
  std::printf ("%-28s %12.1f %14s %14s\n", "CGAL exact (oracle)", oracle_ms / source_count, "0", "0");
  auto row = [&] (const char* name, const Accuracy& a) {
    std::printf ("%-28s %12.2f %13.3f%% %13.3f%%\n", name, a.milliseconds / source_count,
                 100.0 * a.mean / a.samples, 100.0 * a.max);
  };
  row ("CGAL heat method (iDT)", acc_heat);
  row ("pcl_kinematics Dijkstra", acc_dijkstra);
  row ("pcl_kinematics fast marching", acc_marching);
  std::printf ("CGAL heat method set-up (factorisation): %.1f ms\n", heat_setup);
  return 0;
}
