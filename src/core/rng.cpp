#include "lrwalk/core/rng.hpp"

#include "lrwalk/core/detmath.hpp"
#include "lrwalk/core/sincos.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace lrwalk {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {
std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

Rng::Rng(StreamPurpose purpose, std::initializer_list<std::uint64_t> key)
    : Rng(purpose, std::span<const std::uint64_t>(key.begin(), key.size())) {}

Rng::Rng(StreamPurpose purpose, std::span<const std::uint64_t> key) {
  // hash the key: fold each element into a SplitMix64 chain, starting from the purpose
  std::uint64_t h = static_cast<std::uint64_t>(purpose) * 0xd1b54a32d192ed03ULL;
  for (std::uint64_t k : key) {
    std::uint64_t st = h ^ k;
    h = splitmix64(st) ^ rotl(h, 17);
  }
  seed_from(h);
}

Rng::Rng(std::uint64_t seed) { seed_from(seed); }

void Rng::seed_from(std::uint64_t seed) {
  std::uint64_t st = seed;
  for (auto& s : s_) s = splitmix64(st);
}

std::uint64_t Rng::next_u64() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

std::uint64_t Rng::below(std::uint64_t n) {
  // rejection sampling on the top bits: no modulo bias, same result on every platform
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x;
  do {
    x = next_u64();
  } while (x >= limit);
  return x % n;
}

bool Rng::bernoulli(double p) { return uniform() < p; }

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_normal_;
  }
  // Box-Muller on (0, 1] x [0, 1): u1 never 0, so the log is finite
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  // (log, sin and cos of lrwalk's own: the same draws with every C library, core/detmath.hpp)
  const double r = std::sqrt(-2.0 * core::log(u1));
  const core::SinCos sc = core::sin_cos(2.0 * std::numbers::pi * u2);
  spare_normal_ = r * sc.sin;
  has_spare_ = true;
  return r * sc.cos;
}

double Rng::normal(double mean, double sd) { return mean + sd * normal(); }

}  // namespace lrwalk
