#include <pcl/kinematics/io/mesh_io.h>

#include "mesh_formats.h"

#include <pcl/kinematics/common/exceptions.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <unordered_map>

namespace pcl {
namespace kinematics {
namespace io {
namespace detail {
namespace {

/** The exact bits of a position; +0 and -0 are made equal so that they weld. */
struct PositionKey
{
  std::uint64_t bits[3];

  bool
  operator== (const PositionKey& other) const
  {
    return bits[0] == other.bits[0] && bits[1] == other.bits[1] && bits[2] == other.bits[2];
  }
};

struct PositionKeyHash
{
  std::size_t
  operator() (const PositionKey& key) const
  {
    // splitmix64-style mixing of the three words: coordinates often differ in few bits.
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint64_t word : key.bits)
    {
      h ^= word + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h ^= h >> 31;
      h *= 0xbf58476d1ce4e5b9ull;
    }
    return static_cast<std::size_t> (h ^ (h >> 29));
  }
};

PositionKey
keyOf (const double* xyz)
{
  PositionKey key;
  for (int c = 0; c < 3; ++c)
  {
    const double value = xyz[c] == 0.0 ? 0.0 : xyz[c];  // -0 becomes +0
    std::memcpy (&key.bits[c], &value, sizeof (double));
  }
  return key;
}

const char*
supportedFormats ()
{
  return "expected .ply, .obj, .off or .stl";
}

}  // namespace

void
weldCoincidentVertices (RawMesh& mesh)
{
  // Exact-coordinate welding: corners that a soup file wrote from one shared vertex carry the
  // same bits, so a hash of the bits finds them. Nearly-equal vertices (within a tolerance)
  // are not merged: that would change meshes whose fine detail is below the tolerance.
  const int count = mesh.vertexCount ();
  std::unordered_map<PositionKey, int, PositionKeyHash> first_of;
  first_of.reserve (static_cast<std::size_t> (count));
  std::vector<int> new_index (static_cast<std::size_t> (count));
  std::vector<double> coordinates;
  coordinates.reserve (mesh.coordinates.size ());
  MeshAttributes attributes;
  const bool with_labels = !mesh.attributes.labels.empty ();
  const bool with_colors = !mesh.attributes.colors.empty ();
  for (int v = 0; v < count; ++v)
  {
    const double* xyz = &mesh.coordinates[3 * static_cast<std::size_t> (v)];
    const auto [it, inserted] = first_of.emplace (keyOf (xyz), static_cast<int> (coordinates.size () / 3));
    new_index[v] = it->second;
    if (!inserted)
      continue;
    coordinates.insert (coordinates.end (), xyz, xyz + 3);
    if (with_labels)
      attributes.labels.push_back (mesh.attributes.labels[v]);
    if (with_colors)
      attributes.colors.push_back (mesh.attributes.colors[v]);
  }
  for (int& v : mesh.triangles)
    v = new_index[v];
  mesh.coordinates = std::move (coordinates);
  mesh.attributes = std::move (attributes);
}

Vertices
verticesOf (const RawMesh& mesh)
{
  return Eigen::Map<const Vertices> (mesh.coordinates.data (), mesh.vertexCount (), 3);
}

Faces
facesOf (const RawMesh& mesh)
{
  return Eigen::Map<const Faces> (mesh.triangles.data (),
                                  static_cast<Eigen::Index> (mesh.triangles.size () / 3), 3);
}

RawMesh
loadRawMesh (const std::string& path, FileBuffer& buffer)
{
  const std::string extension = lowerExtension (path);
  if (!isMeshExtension (extension))
  {
    std::error_code error;
    if (!std::filesystem::exists (path, error))
      throw KinematicsException ("file does not exist");
    throw KinematicsException ("unsupported mesh format '" +
                               (extension.empty () ? std::string ("(no extension)") : "." + extension) +
                               "' (" + supportedFormats () + ")");
  }
  const std::string_view data = buffer.read (path);
  RawMesh mesh = extension == "ply"   ? parsePly (data)
                 : extension == "obj" ? parseObj (data)
                 : extension == "off" ? parseOff (data)
                                      : parseStl (data);
  if (mesh.vertexCount () == 0)
  {
    std::string format = extension;
    std::transform (format.begin (), format.end (), format.begin (),
                    [] (unsigned char c) { return static_cast<char> (std::toupper (c)); });
    throw KinematicsException ("the file contains no vertices: an empty mesh, or not a mesh in the " +
                               format + " format");
  }
  // Always weld: besides soups, many exporters write one vertex per texture chart, leaving the
  // surface cut into patches along the seams (the TVMC captures come as ~40 patches).
  weldCoincidentVertices (mesh);
  return mesh;
}

}  // namespace detail

TriangleMesh
loadMesh (const std::string& path, MeshAttributes* attributes)
{
  try
  {
    detail::FileBuffer buffer;
    detail::RawMesh raw = detail::loadRawMesh (path, buffer);
    TriangleMesh mesh (detail::verticesOf (raw), detail::facesOf (raw));
    if (attributes)
      *attributes = std::move (raw.attributes);
    return mesh;
  }
  catch (const KinematicsException& error)
  {
    throw error.withContext (path);
  }
}

void
saveMesh (const std::string& path, const TriangleMesh& mesh, const MeshAttributes& attributes,
          bool ascii)
{
  const auto n = static_cast<std::size_t> (mesh.vertexCount ());
  if (!attributes.labels.empty () && attributes.labels.size () != n)
    throw KinematicsException ("cannot write " + std::to_string (attributes.labels.size ()) +
                               " labels for " + std::to_string (n) + " vertices", path);
  if (!attributes.colors.empty () && attributes.colors.size () != n)
    throw KinematicsException ("cannot write " + std::to_string (attributes.colors.size ()) +
                               " colours for " + std::to_string (n) + " vertices", path);
  const std::string extension = detail::lowerExtension (path);
  std::string content;
  if (extension == "ply")
    content = detail::formatPly (mesh, attributes, ascii);
  else if (extension == "obj")
    content = detail::formatObj (mesh);
  else if (extension == "off")
    content = detail::formatOff (mesh);
  else if (extension == "stl")
    content = detail::formatStl (mesh, ascii);
  else
    throw KinematicsException ("cannot write the mesh format '." + extension + "' (" +
                               detail::supportedFormats () + ")", path);
  detail::writeFileAtomic (path, content);
}

}  // namespace io
}  // namespace kinematics
}  // namespace pcl
