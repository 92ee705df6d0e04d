// STL: a triangle soup, binary (80-byte header, uint32 count, 50 bytes per triangle) or ASCII
// (`solid` ... `facet normal` / `outer loop` / 3 x `vertex x y z` / `endloop` / `endfacet` ...
// `endsolid`). A file is binary when its size is exactly 84 + 50 * count, whatever its first
// bytes say: binary files whose header starts with "solid" exist in the wild.

#include "byte_order.h"
#include "mesh_formats.h"
#include "text_parsing.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace detail {
namespace {

constexpr std::size_t kBinaryHeaderSize = 84;
constexpr std::size_t kBinaryTriangleSize = 50;

bool
isBinaryStl (std::string_view data)
{
  if (data.size () < kBinaryHeaderSize)
    return false;
  const auto count = loadLittleEndian<std::uint32_t> (data.data () + 80);
  return data.size () == kBinaryHeaderSize + kBinaryTriangleSize * static_cast<std::size_t> (count);
}

bool
startsWithSolid (std::string_view data)
{
  std::size_t start = 0;
  while (start < data.size () && isSpace (data[start]))
    ++start;
  return data.compare (start, 5, "solid") == 0 &&
         (start + 5 == data.size () || isSpace (data[start + 5]));
}

RawMesh
parseBinaryStl (std::string_view data)
{
  const auto count = loadLittleEndian<std::uint32_t> (data.data () + 80);
  RawMesh mesh;
  mesh.coordinates.reserve (9 * static_cast<std::size_t> (count));
  mesh.triangles.reserve (3 * static_cast<std::size_t> (count));
  for (std::uint32_t t = 0; t < count; ++t)
  {
    // 12 bytes of normal (recomputed from the corners when needed), 36 of corners, 2 spare.
    const char* corners = data.data () + kBinaryHeaderSize + kBinaryTriangleSize * t + 12;
    for (int k = 0; k < 9; ++k)
    {
      const float value = loadLittleEndian<float> (corners + 4 * k);
      if (!std::isfinite (value))
        throwParseError ("", "triangle " + std::to_string (t) +
                                 " has a corner coordinate that is NaN or infinite");
      mesh.coordinates.push_back (value);
    }
    const int first = static_cast<int> (3 * t);
    mesh.triangles.insert (mesh.triangles.end (), {first, first + 1, first + 2});
  }
  return mesh;
}

/** Walks ASCII STL word by word, knowing its line. */
class StlCursor
{
public:
  explicit StlCursor (std::string_view data) : p_ (data.data ()), end_ (data.data () + data.size ()) {}

  /** The next word, empty at the end of the file. */
  std::string_view
  word ()
  {
    while (p_ != end_ && isSpace (*p_))
      line_ += *p_++ == '\n';
    const char* start = p_;
    p_ = tokenEnd (p_, end_);
    return std::string_view (start, static_cast<std::size_t> (p_ - start));
  }

  /** The next word as a number; \a what names it in errors. */
  double
  number (const char* what)
  {
    const std::string_view token = word ();
    if (token.empty ())
      throwParseError ("", std::string ("the file ends inside ") + what + ": truncated");
    double value = 0.0;
    const char* after = parseDouble (token.data (), token.data () + token.size (), value);
    if (after != token.data () + token.size ())
      throwParseError (lineLabel (line_), quoteToken (token.data (), token.data () + token.size ()) +
                                              " in " + what + " is not a number");
    return value;
  }

  /** Drops the rest of the line (the name after `solid` / `endsolid`). */
  void
  skipLine ()
  {
    while (p_ != end_ && *p_ != '\n')
      ++p_;
  }

  /** The current line, for messages. */
  long long
  line () const { return line_; }

private:
  const char* p_;
  const char* end_;
  long long line_ = 1;
};

RawMesh
parseAsciiStl (std::string_view data)
{
  if (std::memchr (data.data (), '\0', std::min<std::size_t> (data.size (), 4096)))
    throwParseError ("", "not an STL file: it starts with 'solid' but contains binary data, and its "
                         "size does not match a binary STL");
  RawMesh mesh;
  StlCursor cursor (data);
  std::vector<int> polygon;
  bool in_solid = false;
  bool in_loop = false;
  long long facets = 0;
  for (std::string_view word = cursor.word (); !word.empty (); word = cursor.word ())
  {
    if (word == "solid")
    {
      if (in_solid)
        throwParseError (lineLabel (cursor.line ()), "'solid' inside a solid");
      in_solid = true;
      cursor.skipLine ();
    }
    else if (word == "endsolid")
    {
      if (!in_solid || in_loop)
        throwParseError (lineLabel (cursor.line ()), "unexpected 'endsolid'");
      in_solid = false;
      cursor.skipLine ();
    }
    else if (!in_solid)
      throwParseError (lineLabel (cursor.line ()), "unexpected " +
                                                       quoteToken (word.data (), word.data () + word.size ()) +
                                                       " outside 'solid' ... 'endsolid'");
    else if (word == "facet")
    {
      if (cursor.word () != "normal")
        throwParseError (lineLabel (cursor.line ()), "'facet' must be followed by 'normal'");
      for (int c = 0; c < 3; ++c)
        cursor.number ("a facet normal");  // recomputed from the corners when needed
      ++facets;
    }
    else if (word == "outer")
    {
      if (cursor.word () != "loop" || in_loop)
        throwParseError (lineLabel (cursor.line ()), "misplaced 'outer loop'");
      in_loop = true;
      polygon.clear ();
    }
    else if (word == "vertex")
    {
      if (!in_loop)
        throwParseError (lineLabel (cursor.line ()), "'vertex' outside 'outer loop'");
      double xyz[3];
      for (double& value : xyz)
        value = cursor.number ("a vertex");
      if (!std::isfinite (xyz[0]) || !std::isfinite (xyz[1]) || !std::isfinite (xyz[2]))
        throwParseError (lineLabel (cursor.line ()), "facet " + std::to_string (std::max (facets - 1, 0LL)) +
                                                         " has a corner coordinate that is NaN or infinite");
      polygon.push_back (mesh.vertexCount ());
      mesh.coordinates.insert (mesh.coordinates.end (), {xyz[0], xyz[1], xyz[2]});
    }
    else if (word == "endloop")
    {
      if (!in_loop || polygon.size () < 3)
        throwParseError (lineLabel (cursor.line ()), "a facet loop needs at least three vertices");
      for (std::size_t k = 1; k + 1 < polygon.size (); ++k)
        mesh.triangles.insert (mesh.triangles.end (), {polygon[0], polygon[k], polygon[k + 1]});
      in_loop = false;
    }
    else if (word == "endfacet")
    {
      if (in_loop)
        throwParseError (lineLabel (cursor.line ()), "'endfacet' before 'endloop'");
    }
    else
      throwParseError (lineLabel (cursor.line ()), "unexpected " +
                                                       quoteToken (word.data (), word.data () + word.size ()) +
                                                       " in an ASCII STL file");
  }
  if (in_solid)
    throwParseError ("", "the file ends before 'endsolid': truncated");
  return mesh;
}

}  // namespace

RawMesh
parseStl (std::string_view data)
{
  if (isBinaryStl (data))
    return parseBinaryStl (data);
  if (startsWithSolid (data))
    return parseAsciiStl (data);
  if (data.size () < kBinaryHeaderSize)
    throwParseError ("", "not an STL file: it does not start with 'solid' and has " +
                             std::to_string (data.size ()) + " bytes, fewer than the 84 of a binary STL header");
  const auto count = loadLittleEndian<std::uint32_t> (data.data () + 80);
  throwParseError ("", "not an STL file, or a truncated one: it does not start with 'solid', and a "
                       "binary STL of " + std::to_string (count) + " triangles would have " +
                       std::to_string (kBinaryHeaderSize + kBinaryTriangleSize * static_cast<std::size_t> (count)) +
                       " bytes, not " + std::to_string (data.size ()));
}

std::string
formatStl (const TriangleMesh& mesh, bool ascii)
{
  const Faces& faces = mesh.faces ();
  const auto normalOf = [&] (Eigen::Index f) -> Eigen::Vector3f {
    const Eigen::Vector3d a = mesh.vertex (faces (f, 0));
    const Eigen::Vector3d n = (mesh.vertex (faces (f, 1)) - a).cross (mesh.vertex (faces (f, 2)) - a);
    const double length = n.norm ();
    return length > 0.0 ? Eigen::Vector3f ((n / length).cast<float> ()) : Eigen::Vector3f::Zero ();
  };

  std::string out;
  if (ascii)
  {
    // Floats printed shortest-exact: reading back gives the same floats, so welding finds the
    // shared corners again.
    const auto appendFloat = [&out] (float value) {
      char buffer[32];
      const auto result = std::to_chars (buffer, buffer + sizeof (buffer), value);
      out.append (buffer, result.ptr);
    };
    out.reserve (static_cast<std::size_t> (faces.rows ()) * 200);
    out += "solid pcl_kinematics\n";
    for (Eigen::Index f = 0; f < faces.rows (); ++f)
    {
      const Eigen::Vector3f n = normalOf (f);
      out += "  facet normal ";
      for (int c = 0; c < 3; ++c)
      {
        appendFloat (n[c]);
        out += c < 2 ? ' ' : '\n';
      }
      out += "    outer loop\n";
      for (int k = 0; k < 3; ++k)
      {
        out += "      vertex ";
        for (int c = 0; c < 3; ++c)
        {
          appendFloat (static_cast<float> (mesh.vertices () (faces (f, k), c)));
          out += c < 2 ? ' ' : '\n';
        }
      }
      out += "    endloop\n  endfacet\n";
    }
    out += "endsolid pcl_kinematics\n";
    return out;
  }

  // The header must not start with "solid", or naive readers take the file for ASCII.
  std::string header = "binary STL written by pcl_kinematics";
  header.resize (80, ' ');
  out.reserve (kBinaryHeaderSize + kBinaryTriangleSize * static_cast<std::size_t> (faces.rows ()));
  out += header;
  appendLittleEndian (out, static_cast<std::uint32_t> (faces.rows ()));
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
  {
    const Eigen::Vector3f n = normalOf (f);
    for (int c = 0; c < 3; ++c)
      appendLittleEndian (out, n[c]);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        appendLittleEndian (out, static_cast<float> (mesh.vertices () (faces (f, k), c)));
    appendLittleEndian (out, static_cast<std::uint16_t> (0));
  }
  return out;
}

}  // namespace detail
}  // namespace io
}  // namespace kinematics
}  // namespace pcl
