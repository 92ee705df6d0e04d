#pragma once

// Internal to the io module: locale-independent number parsing and formatting on raw
// character ranges, shared by the text formats. std::from_chars / std::to_chars (GCC 12 has
// them for double) are exact, fast and ignore the C locale, unlike strtod and iostreams.

#include <pcl/kinematics/common/exceptions.h>

#include <Eigen/Core>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace pcl {
namespace kinematics {
namespace io {
namespace detail {

/** \brief Space, tab and the carriage return of CRLF files: separators inside a line. */
inline bool
isBlank (char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/** \brief Any separator, newline included. */
inline bool
isSpace (char c)
{
  return isBlank (c) || c == '\n';
}

/** \brief Skips blanks (not newlines) from \a p. */
inline const char*
skipBlanks (const char* p, const char* end)
{
  while (p != end && isBlank (*p))
    ++p;
  return p;
}

/** \brief The end of the token that starts at \a p (the first separator or \a end). */
inline const char*
tokenEnd (const char* p, const char* end)
{
  while (p != end && !isSpace (*p))
    ++p;
  return p;
}

/** \brief Parses a floating-point number at \a p; a leading '+' is accepted. Returns the
  * character after it, or nullptr when there is no number. Overflow gives an infinity (so
  * that the caller's finiteness check names it), underflow gives zero.
  */
inline const char*
parseDouble (const char* p, const char* end, double& value)
{
  if (p != end && *p == '+')
    ++p;
  const auto result = std::from_chars (p, end, value);
  if (result.ec == std::errc ())
    return result.ptr;
  if (result.ec != std::errc::result_out_of_range)
    return nullptr;
  // from_chars leaves the value alone when out of range: tell overflow from underflow by the
  // sign of the exponent (a mantissa alone can only overflow).
  const std::string_view text (p, static_cast<std::size_t> (result.ptr - p));
  const std::size_t e = text.find_first_of ("eE");
  const bool underflow = e != std::string_view::npos && e + 1 < text.size () && text[e + 1] == '-';
  const double magnitude = underflow ? 0.0 : std::numeric_limits<double>::infinity ();
  value = (!text.empty () && text[0] == '-') ? -magnitude : magnitude;
  return result.ptr;
}

/** \brief Parses a decimal integer at \a p; a leading '+' is accepted. Returns the character
  * after it, or nullptr when there is no integer or it does not fit.
  */
inline const char*
parseInteger (const char* p, const char* end, long long& value)
{
  if (p != end && *p == '+')
    ++p;
  const auto result = std::from_chars (p, end, value);
  return result.ec == std::errc () ? result.ptr : nullptr;
}

/** \brief The token at \a p for an error message, shortened and made printable. */
inline std::string
quoteToken (const char* p, const char* end)
{
  std::string token;
  for (; p != end && !isSpace (*p) && token.size () < 24; ++p)
    token += (static_cast<unsigned char> (*p) >= 32 && static_cast<unsigned char> (*p) < 127) ? *p : '?';
  return "'" + token + "'";
}

/** \brief Appends the shortest text that reads back as exactly \a value. */
inline void
appendDouble (std::string& out, double value)
{
  char buffer[32];
  const auto result = std::to_chars (buffer, buffer + sizeof (buffer), value);
  out.append (buffer, result.ptr);
}

/** \brief Appends \a value in decimal. */
inline void
appendInteger (std::string& out, long long value)
{
  char buffer[24];
  const auto result = std::to_chars (buffer, buffer + sizeof (buffer), value);
  out.append (buffer, result.ptr);
}

/** \brief Appends one text line per triangle: \a prefix, then the three corner indices plus
  * \a index_base (OBJ: "f", 1; OFF and ASCII PLY: "3", 0).
  */
template <typename FaceArray>
void
appendTriangleLines (std::string& out, const FaceArray& faces, char prefix, int index_base)
{
  for (Eigen::Index f = 0; f < faces.rows (); ++f)
  {
    out += prefix;
    for (int c = 0; c < 3; ++c)
    {
      out += ' ';
      appendInteger (out, faces (f, c) + index_base);
    }
    out += '\n';
  }
}

/** \brief Throws the exception of a parser: \a where ("line 12") and the reason. */
[[noreturn]] inline void
throwParseError (const std::string& where, const std::string& reason)
{
  throw KinematicsException (where.empty () ? reason : where + ": " + reason);
}

/** \brief "line N", for error messages. */
inline std::string
lineLabel (long long line)
{
  return "line " + std::to_string (line);
}

}  // namespace detail
}  // namespace io
}  // namespace kinematics
}  // namespace pcl
