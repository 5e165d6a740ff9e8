// Distance filters of the cell list, portable and AVX-512 (see cellHits.h).
#include "cellHits.h"

#include "kernelChoice.h"
#include "simdPack.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define DPDCORE_HAVE_AVX512_SCAN 1
#endif

namespace dpd {

int hitScanPortable(const double* __restrict X, const double* __restrict Y,
                    const double* __restrict Z, int begin, int end, double xa, double ya,
                    double za, double rc2, int* __restrict hm) {
  int n = 0, m = begin;
#if DPDCORE_HAVE_D2
  const __m128d vrc2 = _mm_set1_pd(rc2);
  const __m128d vx = _mm_set1_pd(xa), vy = _mm_set1_pd(ya), vz = _mm_set1_pd(za);
  for (; m + 1 < end; m += 2) {
    const __m128d dx = _mm_sub_pd(vx, _mm_loadu_pd(X + m));
    const __m128d dy = _mm_sub_pd(vy, _mm_loadu_pd(Y + m));
    const __m128d dz = _mm_sub_pd(vz, _mm_loadu_pd(Z + m));
    const __m128d r2 =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
    const int hit = _mm_movemask_pd(_mm_cmplt_pd(r2, vrc2));
    hm[n] = m;
    n += hit & 1;
    hm[n] = m + 1;
    n += hit >> 1;
  }
#endif
  for (; m < end; ++m) {
    const double dx = xa - X[m], dy = ya - Y[m], dz = za - Z[m];
    hm[n] = m;
    n += (dx * dx + dy * dy + dz * dz < rc2);
  }
  return n;
}

#if DPDCORE_HAVE_AVX512_SCAN
namespace {

// Compress into a register, then one plain store: the memory form of
// vpcompressd is microcoded (slow) on some CPUs.
__attribute__((target("avx512f,avx512vl,avx512dq"))) int hitScanAvx512(
    const double* __restrict X, const double* __restrict Y, const double* __restrict Z,
    int begin, int end, double xa, double ya, double za, double rc2, int* __restrict hm) {
  int n = 0;
  const __m512d vrc2 = _mm512_set1_pd(rc2);
  const __m512d vx = _mm512_set1_pd(xa), vy = _mm512_set1_pd(ya), vz = _mm512_set1_pd(za);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int m = begin; m < end; m += 8) {
    const int left = end - m;
    const __mmask8 in = left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1u);
    const __m512d dx = _mm512_sub_pd(vx, _mm512_maskz_loadu_pd(in, X + m));
    const __m512d dy = _mm512_sub_pd(vy, _mm512_maskz_loadu_pd(in, Y + m));
    const __m512d dz = _mm512_sub_pd(vz, _mm512_maskz_loadu_pd(in, Z + m));
    const __m512d r2 = _mm512_add_pd(
        _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    const __mmask8 hit = _mm512_mask_cmp_pd_mask(in, r2, vrc2, _CMP_LT_OQ);
    const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(m), iota);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(hm + n), _mm256_maskz_compress_epi32(hit, idx));
    n += __builtin_popcount(hit);
  }
  return n;
}

}  // namespace
#endif

HitScan hitScan() {
#if DPDCORE_HAVE_AVX512_SCAN
  if (avx512Kernels()) return &hitScanAvx512;
#endif
  return &hitScanPortable;
}

}  // namespace dpd
