#pragma once

#include <pcl/kinematics/common/triangle_mesh.h>

#include <array>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {

/** \brief Optional per-vertex data stored beside a mesh in a PLY file. */
struct MeshAttributes
{
  /** \brief One integer per vertex, written as the PLY vertex property `int label`. */
  std::vector<int> labels;
  /** \brief One RGB colour per vertex, written as `uchar red, green, blue`. */
  std::vector<std::array<unsigned char, 3>> colors;
};

/** \brief Reads one triangle mesh; the format follows the extension: .ply (ASCII and binary),
  * .obj, .off, .stl (ASCII and binary). Polygons with more than three corners are fanned into
  * triangles; coincident vertices of a triangle soup (STL, or any file where every face has
  * its own corners) are welded.
  * \param[in] path the file
  * \param[out] attributes when not null, receives the `label` and colour vertex properties of
  *            a PLY file (left empty where absent)
  * \throws KinematicsException naming the file and what is wrong (missing, empty, truncated,
  *         not a mesh, NaN or infinite coordinate, face index out of range)
  */
TriangleMesh
loadMesh (const std::string& path, MeshAttributes* attributes = nullptr);

/** \brief Writes \a mesh to \a path in the format of its extension (.ply, .obj, .off, .stl).
  * PLY is written binary little-endian unless \a ascii, with \a attributes as vertex
  * properties. The file appears whole or not at all (written to a temporary name, then renamed).
  * \throws KinematicsException when the file cannot be written or attribute sizes disagree.
  */
void
saveMesh (const std::string& path, const TriangleMesh& mesh, const MeshAttributes& attributes = {},
          bool ascii = false);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
