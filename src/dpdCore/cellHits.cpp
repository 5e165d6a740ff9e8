// Distance filters of the cell list, portable and AVX-512 (see cellHits.h).
#include "cellHits.h"

#include "simdPack.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define DPDCORE_HAVE_AVX512_SCAN 1
#endif

namespace dpd {

int hitScanPortable(const double* __restrict X, const double* __restrict Y,
                    const double* __restrict Z, double rc2, const HitSegments& seg,
                    int* __restrict hb, int* __restrict hs) {
  int n = 0;
#if DPDCORE_HAVE_D2
  const __m128d vrc2 = _mm_set1_pd(rc2);
#endif
  for (int q = 0; q < seg.numSegments; ++q) {
    const double ox = seg.ox[q], oy = seg.oy[q], oz = seg.oz[q];
    const int bEnd = seg.end[q];
    int b = seg.begin[q];
#if DPDCORE_HAVE_D2
    const __m128d vx = _mm_set1_pd(ox), vy = _mm_set1_pd(oy), vz = _mm_set1_pd(oz);
    for (; b + 1 < bEnd; b += 2) {
      const __m128d dx = _mm_sub_pd(vx, _mm_loadu_pd(X + b));
      const __m128d dy = _mm_sub_pd(vy, _mm_loadu_pd(Y + b));
      const __m128d dz = _mm_sub_pd(vz, _mm_loadu_pd(Z + b));
      const __m128d r2 =
          _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
      const int hit = _mm_movemask_pd(_mm_cmplt_pd(r2, vrc2));
      hb[n] = b;
      hs[n] = q;
      n += hit & 1;
      hb[n] = b + 1;
      hs[n] = q;
      n += hit >> 1;
    }
#endif
    for (; b < bEnd; ++b) {
      const double dx = ox - X[b], dy = oy - Y[b], dz = oz - Z[b];
      hb[n] = b;
      hs[n] = q;
      n += (dx * dx + dy * dy + dz * dz < rc2);
    }
  }
  return n;
}

#if DPDCORE_HAVE_AVX512_SCAN
namespace {

// Compress into a register, then one plain store: the memory form of
// vpcompressd is microcoded (slow) on some CPUs.
__attribute__((target("avx512f,avx512vl,avx512dq"))) int hitScanAvx512(
    const double* __restrict X, const double* __restrict Y, const double* __restrict Z,
    double rc2, const HitSegments& seg, int* __restrict hb, int* __restrict hs) {
  int n = 0;
  const __m512d vrc2 = _mm512_set1_pd(rc2);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int q = 0; q < seg.numSegments; ++q) {
    const __m512d vx = _mm512_set1_pd(seg.ox[q]), vy = _mm512_set1_pd(seg.oy[q]),
                  vz = _mm512_set1_pd(seg.oz[q]);
    const __m256i vq = _mm256_set1_epi32(q);
    const int bEnd = seg.end[q];
    for (int b = seg.begin[q]; b < bEnd; b += 8) {
      const int left = bEnd - b;
      const __mmask8 in = left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1u);
      const __m512d dx = _mm512_sub_pd(vx, _mm512_maskz_loadu_pd(in, X + b));
      const __m512d dy = _mm512_sub_pd(vy, _mm512_maskz_loadu_pd(in, Y + b));
      const __m512d dz = _mm512_sub_pd(vz, _mm512_maskz_loadu_pd(in, Z + b));
      const __m512d r2 = _mm512_add_pd(
          _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
      const __mmask8 hit = _mm512_mask_cmp_pd_mask(in, r2, vrc2, _CMP_LT_OQ);
      const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(b), iota);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(hb + n),
                          _mm256_maskz_compress_epi32(hit, idx));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(hs + n), vq);
      n += __builtin_popcount(hit);
    }
  }
  return n;
}

}  // namespace
#endif

HitScan hitScan() {
#if DPDCORE_HAVE_AVX512_SCAN
  static const HitScan best = [] {
    __builtin_cpu_init();
    return (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
            __builtin_cpu_supports("avx512dq"))
               ? &hitScanAvx512
               : &hitScanPortable;
  }();
  return best;
#else
  return &hitScanPortable;
#endif
}

}  // namespace dpd
