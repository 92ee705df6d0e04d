#include <pcl/kinematics/common/exceptions.h>
#include <pcl/kinematics/common/triangle_mesh.h>

#include <Eigen/Geometry>

#include <cmath>

namespace pcl {
namespace kinematics {

TriangleMesh::TriangleMesh ()
  : TriangleMesh (Vertices (0, 3), Faces (0, 3))
{}

TriangleMesh::TriangleMesh (Vertices vertices, Faces faces)
  : vertices_ (std::move (vertices))
{
  validateVertices ();
  topology_ = std::make_shared<const MeshTopology> (static_cast<int> (vertices_.rows ()),
                                                    std::move (faces));
  computeGeometry ();
}

TriangleMesh::TriangleMesh (Vertices vertices, MeshTopology::ConstPtr topology)
  : vertices_ (std::move (vertices)), topology_ (std::move (topology))
{
  if (!topology_)
    throw KinematicsException ("mesh built with a null topology");
  if (topology_->vertexCount () != vertices_.rows ())
    throw KinematicsException ("the topology has " + std::to_string (topology_->vertexCount ()) +
                               " vertices but " + std::to_string (vertices_.rows ()) +
                               " positions were given");
  validateVertices ();
  computeGeometry ();
}

TriangleMesh
TriangleMesh::withVertices (Vertices vertices) const
{
  return TriangleMesh (std::move (vertices), topology_);
}

void
TriangleMesh::validateVertices () const
{
  for (Eigen::Index v = 0; v < vertices_.rows (); ++v)
    if (!vertices_.row (v).allFinite ())
      throw KinematicsException ("vertex " + std::to_string (v) +
                                 " has a coordinate that is NaN or infinite");
}

void
TriangleMesh::computeGeometry ()
{
  const Faces& faces = topology_->faces ();
  const Edges& edges = topology_->edges ();

  edge_lengths_.resize (edges.rows ());
  for (Eigen::Index e = 0; e < edges.rows (); ++e)
    edge_lengths_[e] = (vertices_.row (edges (e, 0)) - vertices_.row (edges (e, 1))).norm ();

  face_areas_.setZero (faces.rows ());
  vertex_areas_.setZero (vertices_.rows ());
  vertex_normals_.setZero (vertices_.rows (), 3);
  for (int f : topology_->validFaces ())
  {
    const Eigen::Vector3d a = vertex (faces (f, 0));
    const Eigen::Vector3d b = vertex (faces (f, 1));
    const Eigen::Vector3d c = vertex (faces (f, 2));
    // The cross product's length is twice the area: it weights each normal by its face.
    const Eigen::Vector3d weighted_normal = (b - a).cross (c - a);
    const double area = 0.5 * weighted_normal.norm ();
    face_areas_[f] = area;
    for (int corner = 0; corner < 3; ++corner)
    {
      vertex_areas_[faces (f, corner)] += area / 3.0;
      vertex_normals_.row (faces (f, corner)) += weighted_normal.transpose ();
    }
  }
  for (Eigen::Index v = 0; v < vertex_normals_.rows (); ++v)
  {
    const double length = vertex_normals_.row (v).norm ();
    if (length > 0.0)
      vertex_normals_.row (v) /= length;
  }
}

Eigen::Vector3d
TriangleMesh::boundingBoxMin () const
{
  return empty () ? Eigen::Vector3d::Zero () : Eigen::Vector3d (vertices_.colwise ().minCoeff ());
}

Eigen::Vector3d
TriangleMesh::boundingBoxMax () const
{
  return empty () ? Eigen::Vector3d::Zero () : Eigen::Vector3d (vertices_.colwise ().maxCoeff ());
}

double
TriangleMesh::boundingBoxDiagonal () const
{
  return (boundingBoxMax () - boundingBoxMin ()).norm ();
}

bool
TriangleMesh::sharesConnectivityWith (const TriangleMesh& other) const
{
  if (topology_ == other.topology_)
    return true;
  return vertexCount () == other.vertexCount () && faces ().rows () == other.faces ().rows () && faces () == other.faces ();
}

}  // namespace kinematics
}  // namespace pcl
