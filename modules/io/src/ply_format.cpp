// PLY (Turk 1994): an ASCII header declaring elements and their typed properties, then the
// body as ASCII text or as little- or big-endian binary. Any element and property layout is
// read; only vertex x/y/z (+ label, red/green/blue) and the face index list are kept.

#include "byte_order.h"
#include "mesh_formats.h"
#include "text_parsing.h"

#include <pcl/kinematics/common/exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace pcl {
namespace kinematics {
namespace io {
namespace detail {
namespace {


enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

/** What the reader does with a scalar vertex property. */
enum class VertexSlot { None, X, Y, Z, Label, Red, Green, Blue };

struct PlyProperty
{
  std::string name;
  PlyType type = PlyType::Float32;  // the item type for a list
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement
{
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader
{
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;
};

bool
parseType (const std::string& name, PlyType& type)
{
  static const struct
  {
    const char* name;
    PlyType type;
  } names[] = {{"char", PlyType::Int8},     {"int8", PlyType::Int8},      {"uchar", PlyType::UInt8},
               {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},    {"int16", PlyType::Int16},
               {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},  {"int", PlyType::Int32},
               {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},    {"uint32", PlyType::UInt32},
               {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
               {"float64", PlyType::Float64}};
  for (const auto& entry : names)
    if (name == entry.name)
    {
      type = entry.type;
      return true;
    }
  return false;
}

bool
isFloatType (PlyType type)
{
  return type == PlyType::Float32 || type == PlyType::Float64;
}

std::size_t
sizeOf (PlyType type)
{
  switch (type)
  {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

std::vector<std::string>
splitBlanks (const char* p, const char* end)
{
  std::vector<std::string> words;
  while ((p = skipBlanks (p, end)) != end)
  {
    const char* word_end = p;
    while (word_end != end && !isBlank (*word_end))
      ++word_end;
    words.emplace_back (p, word_end);
    p = word_end;
  }
  return words;
}

PlyHeader
parseHeader (std::string_view data)
{
  const char* const begin = data.data ();
  const char* const end = begin + data.size ();
  if (data.size () < 4 || std::memcmp (begin, "ply", 3) != 0 || !(begin[3] == '\n' || begin[3] == '\r'))
    throwParseError ("", "not a PLY file: it does not start with the line 'ply'");

  PlyHeader header;
  bool have_format = false;
  const char* p = begin;
  for (long long line = 1;; ++line)
  {
    if (p == end)
      throwParseError ("", "the PLY header has no 'end_header' line (truncated, or not a PLY file)");
    const char* eol = static_cast<const char*> (std::memchr (p, '\n', static_cast<std::size_t> (end - p)));
    if (!eol)
      eol = end;
    const std::vector<std::string> words = splitBlanks (p, eol);
    const std::string where = lineLabel (line) + " of the PLY header";
    if (eol == end && !(words.size () == 1 && words[0] == "end_header"))
      throwParseError ("", "the PLY header has no 'end_header' line (truncated, or not a PLY file)");
    p = eol == end ? end : eol + 1;
    if (line == 1 || words.empty ())
      continue;
    const std::string& keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info")
      continue;
    if (keyword == "end_header")
    {
      if (!have_format)
        throwParseError ("", "the PLY header has no 'format' line");
      header.body_offset = static_cast<std::size_t> (p - begin);
      return header;
    }
    if (keyword == "format")
    {
      if (words.size () < 2)
        throwParseError (where, "'format' needs an encoding");
      if (words[1] == "ascii")
        header.encoding = PlyEncoding::Ascii;
      else if (words[1] == "binary_little_endian")
        header.encoding = PlyEncoding::BinaryLittleEndian;
      else if (words[1] == "binary_big_endian")
        header.encoding = PlyEncoding::BinaryBigEndian;
      else
        throwParseError (where, "unknown PLY encoding '" + words[1] + "'");
      have_format = true;
    }
    else if (keyword == "element")
    {
      long long count = -1;
      if (words.size () < 3 ||
          parseInteger (words[2].data (), words[2].data () + words[2].size (), count) !=
              words[2].data () + words[2].size () ||
          count < 0)
        throwParseError (where, "'element' needs a name and a non-negative count");
      header.elements.push_back (PlyElement{words[1], count, {}});
    }
    else if (keyword == "property")
    {
      if (header.elements.empty ())
        throwParseError (where, "'property' before any 'element'");
      PlyProperty property;
      if (words.size () >= 2 && words[1] == "list")
      {
        if (words.size () < 5)
          throwParseError (where, "'property list' needs a count type, an item type and a name");
        if (!parseType (words[2], property.count_type) || !parseType (words[3], property.type))
          throwParseError (where, "unknown PLY type in '" + words[2] + " " + words[3] + "'");
        if (isFloatType (property.count_type))
          throwParseError (where, "a list count must have an integer type, not '" + words[2] + "'");
        property.is_list = true;
        property.name = words[4];
      }
      else
      {
        if (words.size () < 3)
          throwParseError (where, "'property' needs a type and a name");
        if (!parseType (words[1], property.type))
          throwParseError (where, "unknown PLY type '" + words[1] + "'");
        property.name = words[2];
      }
      header.elements.back ().properties.push_back (property);
    }
    else
      throwParseError (where, "unknown PLY header keyword '" + keyword.substr (0, 24) + "'");
  }
}

/** Reads the values of an ASCII body, one whitespace-separated token at a time. */
class AsciiReader
{
public:
  AsciiReader (const char* p, const char* end, long long first_line)
    : p_ (p), end_ (end), line_ (first_line)
  {}

  void
  enter (const PlyElement& element, long long instance)
  {
    element_ = &element;
    instance_ = instance;
  }

  double
  readScalar (PlyType)
  {
    // Integer properties too: some writers print every value as "3.0".
    const char* token = nextToken ();
    double value = 0.0;
    finishToken (token, parseDouble (token, end_, value), "a number");
    return value;
  }

  long long
  readInteger (PlyType)
  {
    const char* token = nextToken ();
    long long value = 0;
    const char* after = parseInteger (token, end_, value);
    if (after && after != end_ && (*after == '.' || *after == 'e' || *after == 'E'))
    {
      double number = 0.0;  // "3.0" is a fine count or index; "3.5" is not
      after = parseDouble (token, end_, number);
      if (after && number == std::floor (number) && std::fabs (number) < 9.0e18)
        value = static_cast<long long> (number);
      else
        after = nullptr;
    }
    finishToken (token, after, "an integer");
    return value;
  }

  void
  skip (PlyType)
  {
    nextToken ();
    p_ = tokenEnd (p_, end_);
  }

  std::string
  where () const
  {
    return lineLabel (line_);
  }

private:
  const char*
  nextToken ()
  {
    while (p_ != end_ && isSpace (*p_))
      line_ += *p_++ == '\n';
    if (p_ == end_)
      throwParseError ("", "the file ends inside element '" + element_->name + "' (entry " +
                               std::to_string (instance_) + " of " + std::to_string (element_->count) +
                               "): truncated");
    return p_;
  }

  void
  finishToken (const char* token, const char* after, const char* expected)
  {
    if (!after || (after != end_ && !isSpace (*after)))
      throwParseError (where (), quoteToken (token, end_) + " in element '" + element_->name +
                                     "' is not " + expected);
    p_ = after;
  }

  const char* p_;
  const char* end_;
  long long line_;
  const PlyElement* element_ = nullptr;
  long long instance_ = 0;
};

template <typename T>
T
loadBytes (const char* p, bool swap)
{
  char bytes[sizeof (T)];
  std::memcpy (bytes, p, sizeof (T));
  if (swap)
    std::reverse (bytes, bytes + sizeof (T));
  T value;
  std::memcpy (&value, bytes, sizeof (T));
  return value;
}

/** Reads the values of a binary body of either byte order, checking every read against the
  * end of the file so that a short body is an error, not a read past the buffer.
  */
class BinaryReader
{
public:
  BinaryReader (const char* begin, const char* p, const char* end, bool swap)
    : begin_ (begin), p_ (p), end_ (end), swap_ (swap)
  {}

  void
  enter (const PlyElement& element, long long instance)
  {
    element_ = &element;
    instance_ = instance;
  }

  double
  readScalar (PlyType type)
  {
    const char* p = take (sizeOf (type));
    switch (type)
    {
      case PlyType::Int8: return loadBytes<std::int8_t> (p, swap_);
      case PlyType::UInt8: return loadBytes<std::uint8_t> (p, swap_);
      case PlyType::Int16: return loadBytes<std::int16_t> (p, swap_);
      case PlyType::UInt16: return loadBytes<std::uint16_t> (p, swap_);
      case PlyType::Int32: return loadBytes<std::int32_t> (p, swap_);
      case PlyType::UInt32: return loadBytes<std::uint32_t> (p, swap_);
      case PlyType::Float32: return loadBytes<float> (p, swap_);
      case PlyType::Float64: return loadBytes<double> (p, swap_);
    }
    return 0.0;
  }

  long long
  readInteger (PlyType type)
  {
    const double value = readScalar (type);
    // A float item type in an index list: only whole numbers are indices.
    if (!(value == std::floor (value)) || std::fabs (value) > 9.0e18)
      throwParseError (where (), "element '" + element_->name + "' has a non-integer index");
    return static_cast<long long> (value);
  }

  void
  skip (PlyType type)
  {
    take (sizeOf (type));
  }

  /** Skips \a count entries of an element without lists, whose entries have one size. */
  void
  skipFixed (const PlyElement& element, std::size_t entry_size)
  {
    const auto available = static_cast<unsigned long long> (end_ - p_);
    if (entry_size != 0 && static_cast<unsigned long long> (element.count) > available / entry_size)
    {
      enter (element, static_cast<long long> (available / entry_size));
      truncated ();
    }
    p_ += static_cast<std::size_t> (element.count) * entry_size;
  }

  std::string
  where () const
  {
    return "byte " + std::to_string (p_ - begin_);
  }

private:
  const char*
  take (std::size_t size)
  {
    if (static_cast<std::size_t> (end_ - p_) < size)
      truncated ();
    const char* p = p_;
    p_ += size;
    return p;
  }

  [[noreturn]] void
  truncated () const
  {
    throwParseError ("", "the binary body is truncated: the file ends (at byte " +
                             std::to_string (end_ - begin_) + ") inside element '" + element_->name +
                             "', entry " + std::to_string (instance_) + " of " +
                             std::to_string (element_->count));
  }

  const char* begin_;
  const char* p_;
  const char* end_;
  bool swap_;
  const PlyElement* element_ = nullptr;
  long long instance_ = 0;
};

VertexSlot
slotOf (const PlyProperty& property)
{
  if (property.is_list)
    return VertexSlot::None;
  static const struct
  {
    const char* name;
    VertexSlot slot;
  } names[] = {{"x", VertexSlot::X},         {"y", VertexSlot::Y},     {"z", VertexSlot::Z},
               {"label", VertexSlot::Label}, {"red", VertexSlot::Red}, {"green", VertexSlot::Green},
               {"blue", VertexSlot::Blue}};
  for (const auto& entry : names)
    if (property.name == entry.name)
      return entry.slot;
  return VertexSlot::None;
}

unsigned char
toColorChannel (double value, PlyType type)
{
  // Float colours are in [0, 1] by convention; integer ones in [0, 255].
  const double scaled = isFloatType (type) ? value * 255.0 : value;
  return static_cast<unsigned char> (std::lround (std::clamp (scaled, 0.0, 255.0)));
}

/** Reads the body through \a reader (ASCII or binary) into \a mesh. */
template <typename Reader>
void
readBody (const PlyHeader& header, std::size_t body_size, Reader& reader, RawMesh& mesh)
{
  const PlyElement* vertex_element = nullptr;
  for (const PlyElement& element : header.elements)
    if (element.name == "vertex" && !vertex_element)
      vertex_element = &element;
  if (!vertex_element)
    throwParseError ("", "the PLY header declares no 'vertex' element");

  std::vector<VertexSlot> slots;
  bool has[8] = {};
  for (const PlyProperty& property : vertex_element->properties)
  {
    slots.push_back (slotOf (property));
    has[static_cast<int> (slots.back ())] = true;
  }
  const VertexSlot axes[] = {VertexSlot::X, VertexSlot::Y, VertexSlot::Z};
  for (int axis = 0; axis < 3; ++axis)
    if (!has[static_cast<int> (axes[axis])])
      throwParseError ("", std::string ("the PLY vertex element has no scalar property '") +
                               "xyz"[axis] + "'");
  const bool read_labels = has[static_cast<int> (VertexSlot::Label)];
  const bool read_colors = has[static_cast<int> (VertexSlot::Red)] &&
                           has[static_cast<int> (VertexSlot::Green)] &&
                           has[static_cast<int> (VertexSlot::Blue)];
  for (const PlyElement& element : header.elements)
  {
    // Every entry takes at least one byte or character: a count beyond the file's size is a
    // truncated (or corrupt) file, and must not make us reserve gigabytes.
    if (!element.properties.empty () && static_cast<unsigned long long> (element.count) > body_size)
      throwParseError ("", "element '" + element.name + "' declares " + std::to_string (element.count) +
                               " entries but the body has only " + std::to_string (body_size) +
                               " bytes: truncated");
  }
  if (vertex_element->count > std::numeric_limits<int>::max () / 3)
    throwParseError ("", "the PLY file declares too many vertices (" +
                             std::to_string (vertex_element->count) + ")");
  const long long vertex_count = vertex_element->count;

  for (const PlyElement& element : header.elements)
  {
    const bool is_vertex = &element == vertex_element;
    int face_list = -1;
    if (element.name == "face")
      for (std::size_t i = 0; i < element.properties.size (); ++i)
        if (element.properties[i].is_list && (element.properties[i].name == "vertex_indices" ||
                                              element.properties[i].name == "vertex_index"))
          face_list = static_cast<int> (i);
    if (element.name == "face" && element.count > 0 && face_list < 0)
      throwParseError ("", "the PLY face element has no list property 'vertex_indices'");
    if (face_list >= 0 && isFloatType (element.properties[face_list].type))
      throwParseError ("", "the PLY face index list has a floating-point item type");

    if constexpr (std::is_same_v<Reader, BinaryReader>)
    {
      // Elements we do not read and whose entries have one size are skipped in one step.
      const bool has_lists = std::any_of (element.properties.begin (), element.properties.end (),
                                          [] (const PlyProperty& p) { return p.is_list; });
      if (!is_vertex && face_list < 0 && !has_lists)
      {
        std::size_t entry_size = 0;
        for (const PlyProperty& property : element.properties)
          entry_size += sizeOf (property.type);
        reader.skipFixed (element, entry_size);
        continue;
      }
    }
    if (element.properties.empty ())
      continue;

    if (is_vertex)
    {
      mesh.coordinates.reserve (static_cast<std::size_t> (3 * element.count));
      if (read_labels)
        mesh.attributes.labels.reserve (static_cast<std::size_t> (element.count));
      if (read_colors)
        mesh.attributes.colors.reserve (static_cast<std::size_t> (element.count));
    }
    else if (face_list >= 0)
      mesh.triangles.reserve (static_cast<std::size_t> (3 * element.count));

    std::vector<int> polygon;
    for (long long entry = 0; entry < element.count; ++entry)
    {
      reader.enter (element, entry);
      double xyz[3] = {0.0, 0.0, 0.0};
      double label = 0.0;
      std::array<unsigned char, 3> color{0, 0, 0};
      for (std::size_t i = 0; i < element.properties.size (); ++i)
      {
        const PlyProperty& property = element.properties[i];
        if (property.is_list)
        {
          const long long n = reader.readInteger (property.count_type);
          if (n < 0)
            throwParseError (reader.where (), "element '" + element.name + "' entry " +
                                                  std::to_string (entry) + " has a negative list length");
          if (static_cast<int> (i) != face_list)
          {
            for (long long k = 0; k < n; ++k)
              reader.skip (property.type);
            continue;
          }
          if (n < 3)
            throwParseError (reader.where (), "face " + std::to_string (entry) + " has " +
                                                  std::to_string (n) + " corners; at least 3 are needed");
          polygon.clear ();
          for (long long k = 0; k < n; ++k)
          {
            const long long index = reader.readInteger (property.type);
            if (index < 0 || index >= vertex_count)
              throwParseError (reader.where (), "face " + std::to_string (entry) + " uses vertex " +
                                                    std::to_string (index) + ", out of range for " +
                                                    std::to_string (vertex_count) + " vertices");
            polygon.push_back (static_cast<int> (index));
          }
          for (std::size_t k = 1; k + 1 < polygon.size (); ++k)  // fan around the first corner
            mesh.triangles.insert (mesh.triangles.end (), {polygon[0], polygon[k], polygon[k + 1]});
          continue;
        }
        if (!is_vertex)
        {
          reader.skip (property.type);
          continue;
        }
        const VertexSlot slot = slots[i];
        if (slot == VertexSlot::None)
        {
          reader.skip (property.type);
          continue;
        }
        const double value = reader.readScalar (property.type);
        switch (slot)
        {
          case VertexSlot::X: xyz[0] = value; break;
          case VertexSlot::Y: xyz[1] = value; break;
          case VertexSlot::Z: xyz[2] = value; break;
          case VertexSlot::Label: label = value; break;
          case VertexSlot::Red: color[0] = toColorChannel (value, property.type); break;
          case VertexSlot::Green: color[1] = toColorChannel (value, property.type); break;
          case VertexSlot::Blue: color[2] = toColorChannel (value, property.type); break;
          case VertexSlot::None: break;
        }
      }
      if (!is_vertex)
        continue;
      if (!std::isfinite (xyz[0]) || !std::isfinite (xyz[1]) || !std::isfinite (xyz[2]))
        throwParseError (reader.where (), "vertex " + std::to_string (entry) +
                                              " has a coordinate that is NaN or infinite");
      mesh.coordinates.insert (mesh.coordinates.end (), {xyz[0], xyz[1], xyz[2]});
      if (read_labels)
      {
        if (!(label == std::floor (label)) || std::fabs (label) > std::numeric_limits<int>::max ())
          throwParseError (reader.where (), "vertex " + std::to_string (entry) +
                                                " has a label that is not an int");
        mesh.attributes.labels.push_back (static_cast<int> (label));
      }
      if (read_colors)
        mesh.attributes.colors.push_back (color);
    }
  }
}

}  // namespace

RawMesh
parsePly (std::string_view data)
{
  const PlyHeader header = parseHeader (data);
  RawMesh mesh;
  const char* begin = data.data ();
  const char* body = begin + header.body_offset;
  const char* end = begin + data.size ();
  const std::size_t body_size = data.size () - header.body_offset;
  if (header.encoding == PlyEncoding::Ascii)
  {
    const long long header_lines = std::count (begin, body, '\n');
    AsciiReader reader (body, end, header_lines + 1);
    readBody (header, body_size, reader, mesh);
  }
  else
  {
    const bool file_is_little = header.encoding == PlyEncoding::BinaryLittleEndian;
    BinaryReader reader (begin, body, end, file_is_little != kHostIsLittleEndian);
    readBody (header, body_size, reader, mesh);
  }
  return mesh;
}

std::string
formatPly (const TriangleMesh& mesh, const MeshAttributes& attributes, bool ascii)
{
  const Vertices& vertices = mesh.vertices ();
  const Faces& faces = mesh.faces ();
  const bool with_labels = !attributes.labels.empty ();
  const bool with_colors = !attributes.colors.empty ();

  std::string out = "ply\nformat ";
  out += ascii ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
  out += "comment written by pcl_kinematics\n";
  out += "element vertex " + std::to_string (vertices.rows ()) + "\n";
  // Doubles, so that a round trip through the file is exact.
  out += "property double x\nproperty double y\nproperty double z\n";
  if (with_labels)
    out += "property int label\n";
  if (with_colors)
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string (faces.rows ()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";

  if (ascii)
  {
    out.reserve (out.size () + static_cast<std::size_t> (vertices.rows ()) * 64 +
                 static_cast<std::size_t> (faces.rows ()) * 24);
    for (Eigen::Index v = 0; v < vertices.rows (); ++v)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (c > 0)
          out += ' ';
        appendDouble (out, vertices (v, c));
      }
      if (with_labels)
      {
        out += ' ';
        appendInteger (out, attributes.labels[v]);
      }
      if (with_colors)
        for (int c = 0; c < 3; ++c)
        {
          out += ' ';
          appendInteger (out, attributes.colors[v][c]);
        }
      out += '\n';
    }
    appendTriangleLines (out, faces, '3', 0);
    return out;
  }

  const std::size_t vertex_size = 24 + (with_labels ? 4 : 0) + (with_colors ? 3 : 0);
  out.reserve (out.size () + static_cast<std::size_t> (vertices.rows ()) * vertex_size +
               static_cast<std::size_t> (faces.rows ()) * 13);
  for (Eigen::Index v = 0; v < vertices.rows (); ++v)
  {
    for (int c = 0; c < 3; ++c)
      appendLittleEndian (out, vertices (v, c));
    if (with_labels)
      appendLittleEndian (out, static_cast<std::int32_t> (attributes.labels[v]));
    if (with_colors)
      for (int c = 0; c < 3; ++c)
        appendLittleEndian (out, attributes.colors[v][c]);
  }
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
  {
    appendLittleEndian (out, static_cast<std::uint8_t> (3));
    for (int c = 0; c < 3; ++c)
      appendLittleEndian (out, static_cast<std::int32_t> (faces (f, c)));
  }
  return out;
}

}  // namespace detail
}  // namespace io
}  // namespace kinematics
}  // namespace pcl
