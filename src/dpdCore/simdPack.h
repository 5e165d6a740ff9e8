// Lanes of doubles for kernels written once for one edge (T = double) or
// for two edges side by side (T = simd::D2, SSE2: every x86-64 CPU).
//
// A kernel body written with T, the operators below and Pack<T> computes,
// in each lane, exactly the IEEE operations of the scalar body in the same
// order (SSE2 add/sub/mul/div/sqrt are correctly rounded like their scalar
// forms, and -march=x86-64-v2, as libdpdCore is built, has no FMA to
// contract into): the two instantiations give bitwise the same numbers
// (membraneLanesTest.cpp checks that on the edge and triangle passes). Loads and stores stay per lane
// (gathers/scatters of vertex data), so a lane pair that shares a vertex
// is summed in the scalar order if the caller scatters lane 0, then lane 1.
//
// Sums over edges or triangles (energies, total area) are taken lane by
// lane in the scalar order too, so they are bitwise the scalar sums.
//
// Pack<T>: W (lanes), splat(a), gather(f) (lane l = f(l)), lane(v, l),
// allLess(a, b), map(v, f) (a scalar function per lane), int32Halves(b, lo,
// hi) (the signed low/high 32-bit halves of one 64-bit word per lane).
#ifndef DPDCORE_SIMDPACK_H
#define DPDCORE_SIMDPACK_H

#include <cmath>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#define DPDCORE_HAVE_D2 1
#endif

// For kernel bodies called from their loop (GCC and Clang; else plain inline).
#if defined(__GNUC__)
#define DPDCORE_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define DPDCORE_ALWAYS_INLINE inline
#endif

namespace dpd {
namespace simd {

template <class T>
struct Pack;

template <>
struct Pack<double> {
  static constexpr int W = 1;
  static double splat(double a) { return a; }
  template <class F>
  static double gather(F&& f) { return f(0); }
  static double lane(double a, int) { return a; }
  static bool allLess(double a, double b) { return a < b; }
  template <class F>
  static double map(double a, F&& f) { return f(a); }
  static void int32Halves(const std::uint64_t* b, double& lo, double& hi) {
    lo = static_cast<double>(static_cast<std::int32_t>(static_cast<std::uint32_t>(b[0])));
    hi = static_cast<double>(static_cast<std::int32_t>(static_cast<std::uint32_t>(b[0] >> 32)));
  }
};
inline double sqrt(double a) { return std::sqrt(a); }

// A lane type L wrapping one register R, and its arithmetic from the
// intrinsics with prefix P (_mm for SSE2, _mm512 for AVX-512): each an
// IEEE operation lane by lane, -a exact (a sign flip).
#define DPDCORE_LANE_TYPE(L, R, P)                                                    \
  struct L {                                                                          \
    R v;                                                                              \
  };                                                                                  \
  inline L operator+(L a, L b) { return {P##_add_pd(a.v, b.v)}; }                     \
  inline L operator-(L a, L b) { return {P##_sub_pd(a.v, b.v)}; }                     \
  inline L operator*(L a, L b) { return {P##_mul_pd(a.v, b.v)}; }                     \
  inline L operator/(L a, L b) { return {P##_div_pd(a.v, b.v)}; }                     \
  inline L operator-(L a) { return {P##_xor_pd(a.v, P##_set1_pd(-0.0))}; }             \
  inline L sqrt(L a) { return {P##_sqrt_pd(a.v)}; }

#if DPDCORE_HAVE_D2
DPDCORE_LANE_TYPE(D2, __m128d, _mm)

template <>
struct Pack<D2> {
  static constexpr int W = 2;
  static D2 splat(double a) { return {_mm_set1_pd(a)}; }
  template <class F>
  static D2 gather(F&& f) { return {_mm_set_pd(f(1), f(0))}; }
  static double lane(D2 a, int l) {
    return l == 0 ? _mm_cvtsd_f64(a.v) : _mm_cvtsd_f64(_mm_unpackhi_pd(a.v, a.v));
  }
  static bool allLess(D2 a, D2 b) { return _mm_movemask_pd(_mm_cmplt_pd(a.v, b.v)) == 3; }
  template <class F>
  static D2 map(D2 a, F&& f) { return {_mm_set_pd(f(lane(a, 1)), f(lane(a, 0)))}; }
  static void int32Halves(const std::uint64_t* b, D2& lo, D2& hi) {
    // 32-bit elements [b0 lo, b0 hi, b1 lo, b1 hi] -> [b0 lo, b1 lo, b0 hi, b1 hi]
    const __m128i w = _mm_shuffle_epi32(
        _mm_set_epi64x(static_cast<long long>(b[1]), static_cast<long long>(b[0])),
        _MM_SHUFFLE(3, 1, 2, 0));
    lo.v = _mm_cvtepi32_pd(w);
    hi.v = _mm_cvtepi32_pd(_mm_srli_si128(w, 8));
  }
};
#endif

// 3-vectors of lanes, the same operations in the same order as kmath::V3
// (membraneGeometry.h).
template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
inline V3<T> operator+(V3<T> a, V3<T> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T>
inline V3<T> operator-(V3<T> a, V3<T> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T>
inline V3<T> operator*(T s, V3<T> a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T>
inline T dot(V3<T> a, V3<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
inline V3<T> cross(V3<T> a, V3<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Column idx(l) of a 3 x N column-major array in lane l. (Column pointers
// first, then constant offsets: with p[3 * i + 1] the compiler built each
// address apart and ran out of registers.)
template <class T, class Index>
inline V3<T> gather3(const double* p, Index&& idx) {
  const double* col[Pack<T>::W];
  for (int l = 0; l < Pack<T>::W; ++l) col[l] = p + 3 * static_cast<std::ptrdiff_t>(idx(l));
  return {Pack<T>::gather([&](int l) { return col[l][0]; }),
          Pack<T>::gather([&](int l) { return col[l][1]; }),
          Pack<T>::gather([&](int l) { return col[l][2]; })};
}
// Lane l of a into column i of p: += (sign > 0) or -= (sign < 0).
template <class T>
inline void addLane(double* p, int i, V3<T> a, int l) {
  double* q = p + 3 * static_cast<std::ptrdiff_t>(i);
  q[0] += Pack<T>::lane(a.x, l);
  q[1] += Pack<T>::lane(a.y, l);
  q[2] += Pack<T>::lane(a.z, l);
}
template <class T>
inline void subLane(double* p, int i, V3<T> a, int l) {
  double* q = p + 3 * static_cast<std::ptrdiff_t>(i);
  q[0] -= Pack<T>::lane(a.x, l);
  q[1] -= Pack<T>::lane(a.y, l);
  q[2] -= Pack<T>::lane(a.z, l);
}

}  // namespace simd
}  // namespace dpd

#endif
