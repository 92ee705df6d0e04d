#pragma once

// Internal to the io module: little-endian values in binary PLY and STL files, whatever the
// host's byte order.

#include <algorithm>
#include <cstring>
#include <string>

namespace pcl {
namespace kinematics {
namespace io {
namespace detail {

/** \brief True on little-endian hosts (x86, ARM as configured by Debian). */
constexpr bool kHostIsLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

/** \brief The value of type T stored little-endian at \a p. */
template <typename T>
T
loadLittleEndian (const char* p)
{
  char bytes[sizeof (T)];
  std::memcpy (bytes, p, sizeof (T));
  if (!kHostIsLittleEndian)
    std::reverse (bytes, bytes + sizeof (T));
  T value;
  std::memcpy (&value, bytes, sizeof (T));
  return value;
}

/** \brief Appends \a value to \a out in little-endian byte order. */
template <typename T>
void
appendLittleEndian (std::string& out, T value)
{
  char bytes[sizeof (T)];
  std::memcpy (bytes, &value, sizeof (T));
  if (!kHostIsLittleEndian)
    std::reverse (bytes, bytes + sizeof (T));
  out.append (bytes, sizeof (T));
}

}  // namespace detail
}  // namespace io
}  // namespace kinematics
}  // namespace pcl
