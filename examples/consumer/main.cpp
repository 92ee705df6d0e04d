// Writes a tetrahedron as PLY, reads it back through pcl_kinematics::io, and hands it to PCL:
// the round trip a PCL user does first.
#include <pcl/kinematics/io/mesh_io.h>
#include <pcl/kinematics/io/pcl_conversions.h>
#include <pcl/kinematics/synthetic/primitives.h>
#include <pcl/kinematics/topology/topology_segmenter.h>

#include <cstdio>
#include <string>

int
main (int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : "tetrahedron.ply";
  pcl::kinematics::Vertices vertices (4, 3);
  vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  pcl::kinematics::Faces faces (4, 3);
  faces << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  pcl::kinematics::io::saveMesh (path, pcl::kinematics::TriangleMesh (vertices, faces));

  const pcl::kinematics::TriangleMesh mesh = pcl::kinematics::io::loadMesh (path);
  const pcl::PolygonMesh polygon_mesh = pcl::kinematics::io::toPolygonMesh (mesh);
  std::printf ("%d vertices, %zu polygons, Euler characteristic %d\n", mesh.vertexCount (),
               polygon_mesh.polygons.size (), mesh.topology ().eulerCharacteristic ());

  // Step I on a two-frame sequence: a sphere, then a torus (a change of genus).
  auto sequence = std::make_shared<pcl::kinematics::MeshSequence> ();
  sequence->addFrame (pcl::kinematics::synthetic::makeIcosphere (1.0, 3));
  sequence->addFrame (pcl::kinematics::synthetic::makeTorus (2.0, 0.5, 48, 16));
  pcl::kinematics::TopologySegmenter segmenter;
  segmenter.setInputSequence (sequence);
  std::vector<pcl::kinematics::Interval> intervals;
  segmenter.segment (intervals);
  std::printf ("%zu intervals\n", intervals.size ());
  return mesh.vertexCount () == 4 && polygon_mesh.polygons.size () == 4 && intervals.size () == 2 ? 0 : 1;
}
