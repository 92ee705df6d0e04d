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

/** \brief Reads one triangle mesh; the format follows the extension (case-insensitive):
  * .ply (ASCII, binary little- and big-endian, any element/property layout), .obj, .off,
  * .stl (ASCII and binary; binary when the size is exactly 84 + 50 * triangle count).
  *
  * Polygons with more than three corners are fanned into triangles around their first
  * corner. Vertices with bitwise-equal coordinates become one: that welds triangle soups (every
  * STL file) and surfaces that an exporter cut into patches along texture seams; it is exact
  * welding, no tolerance, so nearly-equal vertices stay apart. Vertices that no face uses are
  * kept; a file without faces gives a mesh without faces (a point set). The file is read whole
  * into memory and parsed there (std::from_chars: exact and locale-independent).
  * \param[in] path the file
  * \param[out] attributes when not null, receives the `label` (any numeric type, converted to
  *            int) and `red`/`green`/`blue` vertex properties of a PLY file (integer colours as
  *            they are, float colours scaled from [0, 1]); left empty where absent and for the
  *            other formats
  * \throws KinematicsException naming the file and what is wrong (missing, empty, truncated,
  *         no vertices, not a mesh of that format, NaN or infinite coordinate, face index out
  *         of range, a face of fewer than three corners), with the line or byte where known
  */
TriangleMesh
loadMesh (const std::string& path, MeshAttributes* attributes = nullptr);

/** \brief Writes \a mesh to \a path in the format of its extension (.ply, .obj, .off, .stl).
  *
  * PLY is written binary little-endian unless \a ascii, with double coordinates (an exact
  * round trip), `int label` and `uchar red, green, blue` when \a attributes has them. OBJ and
  * OFF print the shortest decimal text that reads back exactly. STL is binary unless \a ascii,
  * in float precision as the format demands. Only PLY stores \a attributes; the other formats
  * ignore them. The file appears whole or not at all (written to a temporary name in the same
  * folder, then renamed over \a path).
  * \throws KinematicsException when the folder does not exist, the file cannot be written,
  *         the extension is unknown or the attribute sizes disagree with the vertex count.
  */
void
saveMesh (const std::string& path, const TriangleMesh& mesh, const MeshAttributes& attributes = {},
          bool ascii = false);

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
