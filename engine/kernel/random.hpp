// Counter-based random numbers for dispersion studies. A draw is a pure
// function of (study seed, run index, stream name, draw counter): SplitMix64's
// finaliser hashes the counter, and the uniform -> normal transforms are our
// own (Box-Muller), so the numbers are the same on every platform and library
// version (std:: distributions are not specified bit for bit), and run K can be
// re-run alone with exactly the inputs it had in the full study.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

namespace arfds::mc {

// SplitMix64 (Steele, Lea, Flood 2014): one step of the generator, used as a
// 64-bit mixing function of its argument.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

constexpr std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

// One named stream of a run. Streams are keyed by name so that adding or
// removing a dispersion does not change the draws of the others.
class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t run, std::string_view name)
      : key_(splitmix64(splitmix64(splitmix64(seed) ^ run) ^ fnv1a64(name))) {}

  std::uint64_t next_u64() { return splitmix64(key_ + 0x632BE59BD9B4E019ull * ++counter_); }
  // Uniform on the open interval (0, 1): 53 random bits, centred in their cell.
  double uniform01() { return (static_cast<double>(next_u64() >> 11) + 0.5) * 0x1.0p-53; }
  // Standard normal by Box-Muller (the cosine branch; one normal per two uniforms,
  // so every draw uses a fixed number of counter values).
  double normal() {
    const double u1 = uniform01(), u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586476925 * u2);
  }
  std::uint64_t draws() const { return counter_; }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace arfds::mc
