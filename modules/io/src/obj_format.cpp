// Wavefront OBJ: `v x y z` vertex lines and `f` polygon lines whose corners are `v`, `v/vt`,
// `v/vt/vn` or `v//vn`, 1-based or negative (relative to the vertices read so far). Texture
// coordinates, normals, groups, materials and every other statement are ignored.

#include "mesh_formats.h"
#include "text_parsing.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace detail {
namespace {

/** True when the line at \a p starts with the one-letter statement \a letter. */
bool
isStatement (const char* p, const char* eol, char letter)
{
  return p != eol && *p == letter && (p + 1 == eol || isBlank (p[1]));
}

void
parseVertexLine (const char* p, const char* eol, long long line, RawMesh& mesh)
{
  double xyz[3];
  for (double& value : xyz)
  {
    p = skipBlanks (p, eol);
    if (p == eol || *p == '#')
      throwParseError (lineLabel (line), "a vertex needs three coordinates");
    const char* after = parseDouble (p, eol, value);
    if (!after || (after != eol && !isBlank (*after)))
      throwParseError (lineLabel (line), quoteToken (p, eol) + " is not a number");
    if (!std::isfinite (value))
      throwParseError (lineLabel (line), "vertex " + std::to_string (mesh.vertexCount ()) +
                                             " has a coordinate that is NaN or infinite (" +
                                             quoteToken (p, eol) + ")");
    p = after;
  }
  // A fourth value (w) or vertex colours may follow; they are not needed.
  mesh.coordinates.insert (mesh.coordinates.end (), {xyz[0], xyz[1], xyz[2]});
}

/** Largest 1-based index seen, to check forward references once all vertices are known. */
struct ForwardReference
{
  long long index = 0;
  long long line = 0;
};

void
parseFaceLine (const char* p, const char* eol, long long line, RawMesh& mesh,
               std::vector<int>& polygon, ForwardReference& largest)
{
  polygon.clear ();
  const long long known = mesh.vertexCount ();
  while ((p = skipBlanks (p, eol)) != eol && *p != '#')
  {
    long long index = 0;
    const char* after = parseInteger (p, eol, index);
    if (!after || (after != eol && !isBlank (*after) && *after != '/'))
      throwParseError (lineLabel (line), quoteToken (p, eol) + " is not a vertex index");
    if (index == 0)
      throwParseError (lineLabel (line), "vertex index 0 is invalid (OBJ indices start at 1)");
    if (index < 0)
    {
      index += known;  // -1 is the last vertex read so far
      if (index < 0)
        throwParseError (lineLabel (line), "relative index " + quoteToken (p, after) +
                                               " reaches before the first vertex (" +
                                               std::to_string (known) + " vertices so far)");
    }
    else
    {
      if (index > largest.index)
        largest = {index, line};
      index -= 1;
    }
    if (index > std::numeric_limits<int>::max ())
      throwParseError (lineLabel (line), "vertex index " + quoteToken (p, after) + " is too large");
    polygon.push_back (static_cast<int> (index));
    p = tokenEnd (after, eol);  // the /vt/vn part
  }
  if (polygon.size () < 3)
    throwParseError (lineLabel (line), "a face needs at least three vertices, this one has " +
                                           std::to_string (polygon.size ()));
  for (std::size_t k = 1; k + 1 < polygon.size (); ++k)  // fan around the first corner
    mesh.triangles.insert (mesh.triangles.end (), {polygon[0], polygon[k], polygon[k + 1]});
}

}  // namespace

RawMesh
parseObj (std::string_view data)
{
  // OBJ is text: a NUL byte near the start means a binary file (an image, a binary PLY or STL).
  if (std::memchr (data.data (), '\0', std::min<std::size_t> (data.size (), 4096)))
    throwParseError ("", "not an OBJ file: it contains binary data");

  RawMesh mesh;
  // A guess of the sizes that saves most reallocations: a closed surface has twice as many
  // faces as vertices, and its vertex and face lines take about half of the file each (~30
  // and ~15 bytes a line). Pages reserved but not used cost no memory.
  mesh.coordinates.reserve (data.size () / 16);
  mesh.triangles.reserve (data.size () / 8);
  std::vector<int> polygon;
  ForwardReference largest;
  const char* p = data.data ();
  const char* const end = p + data.size ();
  for (long long line = 1; p < end; ++line)
  {
    const char* eol = static_cast<const char*> (std::memchr (p, '\n', static_cast<std::size_t> (end - p)));
    if (!eol)
      eol = end;
    const char* q = skipBlanks (p, eol);
    if (isStatement (q, eol, 'v'))
      parseVertexLine (q + 1, eol, line, mesh);
    else if (isStatement (q, eol, 'f'))
      parseFaceLine (q + 1, eol, line, mesh, polygon, largest);
    p = eol == end ? end : eol + 1;
  }
  if (largest.index > mesh.vertexCount ())
    throwParseError (lineLabel (largest.line), "face index " + std::to_string (largest.index) +
                                                   " is out of range: the file has " +
                                                   std::to_string (mesh.vertexCount ()) + " vertices");
  return mesh;
}

std::string
formatObj (const TriangleMesh& mesh)
{
  const Vertices& vertices = mesh.vertices ();
  const Faces& faces = mesh.faces ();
  std::string out = "# written by pcl_kinematics\n";
  out.reserve (static_cast<std::size_t> (vertices.rows ()) * 60 +
               static_cast<std::size_t> (faces.rows ()) * 24);
  for (Eigen::Index v = 0; v < vertices.rows (); ++v)
  {
    out += 'v';
    for (int c = 0; c < 3; ++c)
    {
      out += ' ';
      appendDouble (out, vertices (v, c));
    }
    out += '\n';
  }
  appendTriangleLines (out, faces, 'f', 1);
  return out;
}

}  // namespace detail
}  // namespace io
}  // namespace kinematics
}  // namespace pcl
