#pragma once

// Internal to the io module: the parsers and writers of each mesh format, and the helpers
// they share. Nothing here is installed.

#include <pcl/kinematics/io/mesh_io.h>

#include <pcl/kinematics/common/triangle_mesh.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace detail {

/** \brief A mesh as a parser produces it, before TriangleMesh validates and derives from it. */
struct RawMesh
{
  /** \brief x, y, z of every vertex, one after the other. */
  std::vector<double> coordinates;
  /** \brief Three vertex indices per triangle, polygons already fanned. */
  std::vector<int> triangles;
  /** \brief Labels and colours where the file has them. */
  MeshAttributes attributes;

  /** \brief Number of vertices. */
  int
  vertexCount () const { return static_cast<int> (coordinates.size () / 3); }
};

/** \brief Memory for file contents that is kept from one file to the next: a sequence
  * loader reads every frame into the same pages instead of faulting in fresh zeroed ones.
  */
class FileBuffer
{
public:
  /** \brief Reads all of \a path into the buffer and returns it (valid until the next read).
    * \throws KinematicsException (without the file name: the caller adds it) when the file is
    * missing, a directory, unreadable or empty.
    */
  std::string_view
  read (const std::string& path);

private:
  std::unique_ptr<char[]> data_;
  std::size_t capacity_ = 0;
};

/** \brief The whole content of \a path, see FileBuffer::read(). */
std::string
readWholeFile (const std::string& path);

/** \brief Writes \a content to \a path atomically: into a temporary file of the same folder,
  * then renamed over \a path, so that readers never see half a file.
  */
void
writeFileAtomic (const std::string& path, const std::string& content);

/** \brief The lower-case extension of \a path without the dot ("ply"), or empty. */
std::string
lowerExtension (const std::string& path);

/** \brief True for the extensions loadMesh() reads. */
bool
isMeshExtension (const std::string& extension);

/** \brief Parsers of one format each; they throw KinematicsException with the reason and
  * the line or byte where it was found, but without the file name.
  */
RawMesh
parsePly (std::string_view data);
/** \copydoc parsePly */
RawMesh
parseObj (std::string_view data);
/** \copydoc parsePly */
RawMesh
parseOff (std::string_view data);
/** \copydoc parsePly */
RawMesh
parseStl (std::string_view data);

/** \brief Reads (into \a buffer), parses, welds when needed and checks one mesh file; errors
  * carry no file name.
  */
RawMesh
loadRawMesh (const std::string& path, FileBuffer& buffer);


/** \brief Merges vertices with bitwise-equal coordinates (+0 and -0 being equal), keeping the
  * first occurrence's attributes, and renumbers the triangles.
  */
void
weldCoincidentVertices (RawMesh& mesh);

/** \brief The vertex positions of \a mesh as an Eigen array. */
Vertices
verticesOf (const RawMesh& mesh);

/** \brief The triangles of \a mesh as an Eigen array. */
Faces
facesOf (const RawMesh& mesh);

/** \brief The mesh as PLY text or bytes. */
std::string
formatPly (const TriangleMesh& mesh, const MeshAttributes& attributes, bool ascii);
/** \brief The mesh as OBJ text. */
std::string
formatObj (const TriangleMesh& mesh);
/** \brief The mesh as OFF text. */
std::string
formatOff (const TriangleMesh& mesh);
/** \brief The mesh as binary (or ASCII) STL. */
std::string
formatStl (const TriangleMesh& mesh, bool ascii);

}  // namespace detail
}  // namespace io
}  // namespace kinematics
}  // namespace pcl
