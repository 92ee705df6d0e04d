// Geomview OFF: an optional `[ST][C][N]OFF` keyword, the counts `V F [E]` (on the keyword's
// line or the next), V vertex lines `x y z [colour/normal/texture values]`, then F face lines
// `n i1 .. in [colour]`. `#` starts a comment anywhere.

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

/** Walks OFF text token by token, skipping comments, knowing its line. */
class OffCursor
{
public:
  explicit OffCursor (std::string_view data) : p_ (data.data ()), end_ (data.data () + data.size ()) {}

  /** Moves to the next token, across line ends and comments; false at the end of the file. */
  bool
  seek ()
  {
    for (;;)
    {
      while (p_ != end_ && isSpace (*p_))
        line_ += *p_++ == '\n';
      if (p_ == end_ || *p_ != '#')
        return p_ != end_;
      while (p_ != end_ && *p_ != '\n')
        ++p_;
    }
  }

  /** True when another token follows on the current line. */
  bool
  moreOnLine () const
  {
    const char* q = skipBlanks (p_, end_);
    return q != end_ && *q != '\n' && *q != '#';
  }

  /** Drops the rest of the current line (colours, normals, texture coordinates). */
  void
  skipLine ()
  {
    while (p_ != end_ && *p_ != '\n')
      ++p_;
  }

  /** The next token as a word. */
  std::string
  word ()
  {
    seek ();
    const char* start = p_;
    p_ = tokenEnd (p_, end_);
    return std::string (start, p_);
  }

  /** The next token as an integer; \a what, \a index and \a count name it in errors. */
  long long
  integer (const char* what, long long index = -1, long long count = 0)
  {
    at (what, index, count);
    long long value = 0;
    finish (parseInteger (p_, end_, value), what, index, count, "an integer");
    return value;
  }

  /** The next token as a number. */
  double
  number (const char* what, long long index = -1, long long count = 0)
  {
    at (what, index, count);
    double value = 0.0;
    finish (parseDouble (p_, end_, value), what, index, count, "a number");
    return value;
  }

  /** The next token, without moving past it. */
  std::string_view
  peekToken ()
  {
    seek ();
    return std::string_view (p_, static_cast<std::size_t> (tokenEnd (p_, end_) - p_));
  }

  /** The first character of the next token, 0 at the end. */
  char
  peek ()
  {
    return seek () ? *p_ : '\0';
  }

  /** The current line, for messages. */
  long long
  line () const { return line_; }

private:
  static std::string
  describe (const char* what, long long index, long long count)
  {
    std::string text = what;
    if (index >= 0)
      text += " " + std::to_string (index) + " of " + std::to_string (count);
    return text;
  }

  void
  at (const char* what, long long index, long long count)
  {
    if (!seek ())
      throwParseError ("", "the file ends before " + describe (what, index, count) + ": truncated");
  }

  void
  finish (const char* after, const char* what, long long index, long long count, const char* expected)
  {
    if (!after || (after != end_ && !isSpace (*after) && *after != '#'))
      throwParseError (lineLabel (line_), describe (what, index, count) + ": " +
                                              quoteToken (p_, end_) + " is not " + expected);
    p_ = after;
  }

  const char* p_;
  const char* end_;
  long long line_ = 1;
};

/** Checks the keyword line: [ST][C][N]OFF; 4OFF, nOFF and binary OFF are not supported. */
void
checkKeyword (OffCursor& cursor)
{
  const std::string keyword = cursor.word ();
  const std::size_t off = keyword.rfind ("OFF");
  if (off == std::string::npos || off + 3 != keyword.size ())
    throwParseError ("", "not an OFF file: it starts with " +
                             quoteToken (keyword.data (), keyword.data () + keyword.size ()) +
                             " instead of 'OFF'");
  const std::string prefix = keyword.substr (0, off);
  if (prefix.find_first_of ("4n") != std::string::npos)
    throwParseError ("", "'" + keyword + "' (4-D or n-D vertices) is not supported");
  if (prefix.find_first_not_of ("STCN") != std::string::npos)
    throwParseError ("", "not an OFF file: unknown keyword '" + keyword + "'");
  if (cursor.moreOnLine ())
  {
    const char next = cursor.peek ();
    if (!(next == '-' || next == '+' || (next >= '0' && next <= '9')))
    {
      const std::string word = cursor.word ();
      if (word == "BINARY")
        throwParseError ("", "binary OFF is not supported");
      throwParseError (lineLabel (cursor.line ()), "unexpected '" + word.substr (0, 24) +
                                                       "' after the OFF keyword");
    }
  }
}

}  // namespace

RawMesh
parseOff (std::string_view data)
{
  if (std::memchr (data.data (), '\0', std::min<std::size_t> (data.size (), 4096)))
    throwParseError ("", "not an OFF file: it contains binary data");
  OffCursor cursor (data);
  const char first = cursor.peek ();
  if (first == '\0')
    throwParseError ("", "the file has nothing but blanks and comments");
  // The keyword is optional: a file may start with its counts.
  const std::string_view token = cursor.peekToken ();
  long long count = 0;
  const bool headerless = parseInteger (token.data (), token.data () + token.size (), count) ==
                          token.data () + token.size ();
  if (!headerless)
    checkKeyword (cursor);

  const long long vertex_count = cursor.integer ("the vertex count");
  const long long face_count = cursor.integer ("the face count");
  if (cursor.moreOnLine ())
    cursor.integer ("the edge count");  // optional, and meaningless to us
  cursor.skipLine ();
  const auto size = static_cast<long long> (data.size ());
  if (vertex_count < 0 || face_count < 0)
    throwParseError ("", "negative vertex or face count");
  // Each vertex and face takes at least two characters: larger counts are a damaged file.
  if (vertex_count > size || face_count > size || vertex_count > std::numeric_limits<int>::max () / 3)
    throwParseError ("", "the header declares " + std::to_string (vertex_count) + " vertices and " +
                             std::to_string (face_count) + " faces, more than a file of " +
                             std::to_string (size) + " bytes can hold: truncated or corrupt");

  RawMesh mesh;
  mesh.coordinates.reserve (static_cast<std::size_t> (3 * vertex_count));
  mesh.triangles.reserve (static_cast<std::size_t> (3 * face_count));
  for (long long v = 0; v < vertex_count; ++v)
  {
    double xyz[3];
    for (double& value : xyz)
      value = cursor.number ("vertex", v, vertex_count);
    if (!std::isfinite (xyz[0]) || !std::isfinite (xyz[1]) || !std::isfinite (xyz[2]))
      throwParseError (lineLabel (cursor.line ()), "vertex " + std::to_string (v) +
                                                       " has a coordinate that is NaN or infinite");
    mesh.coordinates.insert (mesh.coordinates.end (), {xyz[0], xyz[1], xyz[2]});
    cursor.skipLine ();
  }
  std::vector<int> polygon;
  for (long long f = 0; f < face_count; ++f)
  {
    const long long corners = cursor.integer ("face", f, face_count);
    if (corners < 3)
      throwParseError (lineLabel (cursor.line ()), "face " + std::to_string (f) + " has " +
                                                       std::to_string (corners) +
                                                       " corners; at least 3 are needed");
    polygon.clear ();
    for (long long k = 0; k < corners; ++k)
    {
      const long long index = cursor.integer ("face", f, face_count);
      if (index < 0 || index >= vertex_count)
        throwParseError (lineLabel (cursor.line ()), "face " + std::to_string (f) + " uses vertex " +
                                                         std::to_string (index) + ", out of range for " +
                                                         std::to_string (vertex_count) + " vertices");
      polygon.push_back (static_cast<int> (index));
    }
    for (std::size_t k = 1; k + 1 < polygon.size (); ++k)  // fan around the first corner
      mesh.triangles.insert (mesh.triangles.end (), {polygon[0], polygon[k], polygon[k + 1]});
    cursor.skipLine ();  // an optional face colour
  }
  return mesh;
}

std::string
formatOff (const TriangleMesh& mesh)
{
  const Vertices& vertices = mesh.vertices ();
  const Faces& faces = mesh.faces ();
  std::string out = "OFF\n";
  out.reserve (static_cast<std::size_t> (vertices.rows ()) * 60 +
               static_cast<std::size_t> (faces.rows ()) * 24);
  out += std::to_string (vertices.rows ()) + " " + std::to_string (faces.rows ()) + " 0\n";
  for (Eigen::Index v = 0; v < vertices.rows (); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (c > 0)
        out += ' ';
      appendDouble (out, vertices (v, c));
    }
    out += '\n';
  }
  appendTriangleLines (out, faces, '3', 0);
  return out;
}

}  // namespace detail
}  // namespace io
}  // namespace kinematics
}  // namespace pcl
