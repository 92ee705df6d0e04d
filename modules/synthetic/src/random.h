#pragma once

// Private to the synthetic module: a small seeded random generator whose streams are the same
// on every platform (std::normal_distribution and friends are implementation defined).

#include <cmath>
#include <cstdint>
#include <string>

namespace pcl {
namespace kinematics {
namespace synthetic {
namespace detail {

/** \brief SplitMix64 step: the mixing function used to seed and to hash. */
inline std::uint64_t
splitMix64 (std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/** \brief A 64-bit hash of a text, to derive named streams ("noise", "motion", ...). */
inline std::uint64_t
hashText (const std::string& text)
{
  std::uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a
  for (unsigned char c : text)
  {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  return h;
}

/** \brief xoshiro256** seeded from (seed, stream) by SplitMix64. */
class Random
{
public:
  Random (std::uint64_t seed, std::uint64_t stream)
  {
    std::uint64_t state = seed ^ (stream * 0xD1B54A32D192ED03ull);
    for (auto& word : s_)
      word = splitMix64 (state);
  }

  Random (std::uint64_t seed, const std::string& stream, std::uint64_t index = 0)
    : Random (seed, hashText (stream) + index * 0x9E3779B97F4A7C15ull)
  {}

  std::uint64_t
  next ()
  {
    const std::uint64_t result = rotl (s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl (s_[3], 45);
    return result;
  }

  /** \brief Uniform in [0, 1). */
  double
  uniform ()
  {
    return static_cast<double> (next () >> 11) * (1.0 / 9007199254740992.0);
  }

  /** \brief Uniform in [a, b). */
  double
  uniform (double a, double b)
  {
    return a + (b - a) * uniform ();
  }

  /** \brief Uniform integer in [0, n). */
  int
  index (int n)
  {
    return static_cast<int> (uniform () * n) % n;
  }

  /** \brief Standard normal (Box-Muller, one value per call). */
  double
  normal ()
  {
    double u = uniform ();
    while (u <= 1e-300)
      u = uniform ();
    const double v = uniform ();
    return std::sqrt (-2.0 * std::log (u)) * std::cos (2.0 * M_PI * v);
  }

private:
  static std::uint64_t
  rotl (std::uint64_t x, int k)
  {
    return (x << k) | (x >> (64 - k));
  }

  std::uint64_t s_[4];
};

}  // namespace detail
}  // namespace synthetic
}  // namespace kinematics
}  // namespace pcl
