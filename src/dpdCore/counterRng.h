// Counter-based random numbers for the DPD core.
//
// Description
//     A random number is a pure function of (seed, step, stream, i, j, k):
//
//         key  = mix(mix(mix(seed ^ C) + G (step + 1)) + G (stream + 1))
//         bits = mix(key + G pair(i, j)),  pair(i, j) = min(i,j) 2^32 + max(i,j)
//         bits_k = mix(bits + G (k + 1))   (k-th number of the same pair, k >= 1)
//
//     where mix is the SplitMix64 finaliser (Steele, Lea & Flood 2014,
//     "Fast splittable pseudorandom number generators", OOPSLA; Stafford's
//     "variant 13" of MurmurHash3's fmix64) and G = 2^64 / golden ratio.
//     For a fixed key, bits(i, j) is the SplitMix64 sequence sampled at
//     index pair(i, j), which passes BigCrush for sequential indices.
//
//     Consequences that the force kernels rely on:
//     - symmetric: bits(i, j) == bits(j, i), so both particles of a pair see
//       the same number (and the pair force stays antisymmetric);
//     - independent of the order in which pairs are visited, of the number
//       of threads or processes, and of the cell list: a run is reproducible
//       from the seed alone, and a restart needs only (seed, step);
//     - one hash (two 64-bit multiplications) per random number, no state.
//
//     Streams separate the uses (DPD pair noise, membrane viscosity noise,
//     initial conditions); add new ones to rngStream below, never reuse one.
//
// Distributions
//     uniform(i, j)      in [0, 1), 53-bit resolution
//     uniformUnit(i, j)  uniform on [-sqrt(3), sqrt(3)): zero mean, unit
//                        variance. Groot & Warren 1997 (J Chem Phys 107:4423,
//                        sec. II) show that this is as good as a Gaussian for
//                        DPD noise and much cheaper.
//     gaussian(i, j)     standard normal, Box-Muller on two 32-bit halves of
//                        one hash (tails are cut at |z| = 6.66).
//
// Indices i, j are non-negative ints (particle or vertex indices).
#ifndef DPDCORE_COUNTERRNG_H
#define DPDCORE_COUNTERRNG_H

#include <cmath>
#include <cstdint>

namespace dpd {

// Stream numbers: one per independent use of the counter RNG.
namespace rngStream {
constexpr std::uint64_t dpdPair = 1;            // DPD pair random force (dpdPairForce.h)
constexpr std::uint64_t membraneViscosity = 2;  // membrane Wiener matrices (membraneViscosity.h)
constexpr std::uint64_t initialPositions = 3;   // dpdFluid initial positions
constexpr std::uint64_t initialVelocities = 4;  // dpdFluid initial velocities
constexpr std::uint64_t spheroidCorePositions = 5;  // spheroidModel core fill
constexpr std::uint64_t spheroidVelocities = 6;     // spheroidModel initial velocities
constexpr std::uint64_t wallLubrication = 7;        // wall film noise (wallLubrication.h)
}  // namespace rngStream

// SplitMix64 finaliser: a bijection on 64 bits with full avalanche.
inline std::uint64_t splitMix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class CounterRng {
 public:
  static constexpr std::uint64_t golden = 0x9e3779b97f4a7c15ULL;

  // The generator of one time step of one stream. Cheap: construct it once
  // per step (outside the pair loop).
  CounterRng(std::uint64_t seed, std::uint64_t step, std::uint64_t stream)
      : key_(splitMix64(splitMix64(splitMix64(seed ^ 0x5851f42d4c957f2dULL) +
                                   golden * (step + 1)) +
                        golden * (stream + 1))) {}

  // Symmetric in (i, j). i == j is allowed (a per-particle number).
  std::uint64_t bits(int i, int j) const {
    const std::uint64_t lo = static_cast<std::uint32_t>(i < j ? i : j);
    const std::uint64_t hi = static_cast<std::uint32_t>(i < j ? j : i);
    return splitMix64(key_ + golden * ((lo << 32) | hi));
  }
  // bits(lo, hi) for lo <= hi, without the ordering (edge lists that store
  // i < j: one compare and branch fewer per pair).
  std::uint64_t bitsOrdered(int lo, int hi) const {
    return splitMix64(key_ + golden * ((static_cast<std::uint64_t>(static_cast<std::uint32_t>(lo))
                                        << 32) |
                                       static_cast<std::uint32_t>(hi)));
  }
  // k-th number of the pair (k = 0 is bits(i, j)).
  std::uint64_t bits(int i, int j, unsigned k) const {
    const std::uint64_t b = bits(i, j);
    return k == 0 ? b : splitMix64(b + golden * (k + 1));
  }

  static double toUniform(std::uint64_t b) {  // [0, 1)
    return static_cast<double>(b >> 11) * 0x1.0p-53;
  }
  static double toUniformUnit32(std::uint32_t b) {  // the same from 32 bits
    return static_cast<double>(static_cast<std::int32_t>(b)) * (1.7320508075688772 * 0x1.0p-31);
  }
  static double toUniformUnit(std::uint64_t b) {  // [-sqrt 3, sqrt 3), variance 1
    return static_cast<double>(static_cast<std::int64_t>(b)) * (1.7320508075688772 * 0x1.0p-63);
  }
  // Box-Muller: two independent standard normals from one 64-bit word.
  static void toGaussianPair(std::uint64_t b, double& z0, double& z1) {
    const double u1 = (static_cast<double>(b >> 32) + 1.0) * 0x1.0p-32;  // (0, 1]
    const double u2 = static_cast<double>(b & 0xffffffffULL) * 0x1.0p-32;  // [0, 1)
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double phi = 6.283185307179586 * u2;
    z0 = r * std::cos(phi);
    z1 = r * std::sin(phi);
  }

  double uniform(int i, int j, unsigned k = 0) const { return toUniform(bits(i, j, k)); }
  double uniformUnit(int i, int j, unsigned k = 0) const { return toUniformUnit(bits(i, j, k)); }
  double gaussian(int i, int j, unsigned k = 0) const {
    double z0, z1;
    toGaussianPair(bits(i, j, k), z0, z1);
    return z0;
  }

  std::uint64_t key() const { return key_; }

 private:
  std::uint64_t key_;
};

}  // namespace dpd

#endif
