// The membrane's edge pass eight edges at a time (AVX-512 F, VL, DQ): the
// kernel body of membraneEdgeForces.h instantiated for a lane type of eight
// doubles. Run only where kernelChoice.h finds AVX-512; the same IEEE
// operations lane by lane, scattered lane 0 first, so bitwise the numbers
// of the one-edge and two-edge passes (membraneLanesTest.cpp).
//
// This file alone is compiled with -mavx512f -mavx512vl -mavx512dq
// (CMakeLists.txt). Its lane type lives in an unnamed namespace, so every
// function instantiated for it has internal linkage and no AVX-512 code
// can stand in for a portable inline function at link time.
#include "simdPack.h"

#if defined(__AVX512F__) && defined(__AVX512DQ__)
#include <immintrin.h>
// GCC 12 warns inside its own AVX-512 headers (a known false positive).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <cstdint>

namespace dpd {
namespace simd {
namespace {
DPDCORE_LANE_TYPE(D8, __m512d, _mm512)
}  // namespace

// The kernel calls simd::sqrt: a qualified name, found in simd itself
// (beside sqrt(double)), not in the unnamed namespace.
inline D8 sqrt(D8 a) { return {_mm512_sqrt_pd(a.v)}; }

template <>
struct Pack<D8> {
  static constexpr int W = 8;
  static D8 splat(double a) { return {_mm512_set1_pd(a)}; }
  template <class F>
  static D8 gather(F&& f) {
    return {_mm512_setr_pd(f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7))};
  }
  static double lane(D8 a, int l) {
    alignas(64) double t[8];
    _mm512_store_pd(t, a.v);
    return t[l];
  }
  static bool allLess(D8 a, D8 b) { return _mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ) == 0xff; }
  template <class F>
  static D8 map(D8 a, F&& f) {
    alignas(64) double t[8];
    _mm512_store_pd(t, a.v);
    for (double& q : t) q = f(q);
    return {_mm512_load_pd(t)};
  }
  // The signed low and high 32-bit halves of eight 64-bit words.
  static void int32Halves(const std::uint64_t* b, D8& lo, D8& hi) {
    const __m512i w = _mm512_loadu_si512(b);
    lo.v = _mm512_cvtepi32_pd(_mm512_cvtepi64_epi32(w));
    hi.v = _mm512_cvtepi32_pd(_mm512_cvtepi64_epi32(_mm512_srli_epi64(w, 32)));
  }
};

}  // namespace simd
}  // namespace dpd

#include "membraneEdgeForces.h"

namespace dpd {
namespace detail {

template <int M, bool PerHinge>
int membraneEdgeBlocksAvx512(const EdgePassData& c, const MembraneNoise& noise, int numEdges,
                             double& eSpring, double& eBend) {
  int k = 0;
  for (; k + 7 < numEdges; k += 8)
    membraneEdgeBlock<simd::D8, M, PerHinge>(c, noise, k, eSpring, eBend);
  return k;
}

#define DPDCORE_EDGE_BLOCKS(M)                                                              \
  template int membraneEdgeBlocksAvx512<M, false>(const EdgePassData&, const MembraneNoise&, \
                                                  int, double&, double&);                  \
  template int membraneEdgeBlocksAvx512<M, true>(const EdgePassData&, const MembraneNoise&,  \
                                                 int, double&, double&);
DPDCORE_EDGE_BLOCKS(0)
DPDCORE_EDGE_BLOCKS(1)
DPDCORE_EDGE_BLOCKS(2)
DPDCORE_EDGE_BLOCKS(3)
DPDCORE_EDGE_BLOCKS(4)
#undef DPDCORE_EDGE_BLOCKS

}  // namespace detail
}  // namespace dpd
#endif
