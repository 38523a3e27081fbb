#pragma once
// The one source of randomness in sim/: a 64-bit Mersenne Twister with explicitly implemented distributions.
// std::normal_distribution and std::uniform_real_distribution are implementation-defined (libstdc++ and libc++ give
// different sequences for the same engine), so the draws are written out here: a run's numbers depend only on its
// seed and on the platform's libm (std::log, std::sqrt; IEEE-exact for sqrt, correctly rounded in glibc for log).
#include <cstdint>
#include <random>

namespace auvplan::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1): the top 53 bits of one engine output.
  double uniform();
  // Standard normal N(0, 1), Marsaglia's polar method (each accepted pair gives two draws; the spare is cached).
  double normal();
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace auvplan::sim
