// DPD pair values of a batch, scalar and AVX-512 (see dpdPairValues.h).
#include "dpdPairValues.h"

#include "kernelChoice.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define DPDCORE_HAVE_AVX512_PAIRS 1
// GCC 12 warns inside its own AVX-512 headers (a known false positive).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace dpd {

namespace {

// HasIds: identities id[i] (the fluid), else i itself (the core).
// (Pointers copied into restrict locals: through p, every store to an
// output would make the compiler reload the inputs.)
template <bool LinearWeight, bool HasIds>
void valuesScalarLayout(const DpdPairConstants& c, const DpdPairBatch& p) {
  const double* __restrict vx = p.vx;
  const double* __restrict vy = p.vy;
  const double* __restrict vz = p.vz;
  const int* __restrict id = p.id;
  const int* __restrict pa = p.a;
  const int* __restrict pb = p.b;
  const double* __restrict hx = p.dx;
  const double* __restrict hy = p.dy;
  const double* __restrict hz = p.dz;
  const double* __restrict hr = p.r2;
  double* __restrict gx = p.gx;
  double* __restrict gy = p.gy;
  double* __restrict gz = p.gz;
  double* __restrict en = p.energy;
  double* __restrict vir = p.virial;
  const long stride = p.vStride;
  for (int k = 0; k < p.n; ++k) {
    const int a = pa[k], b = pb[k];
    const long sa = stride * a, sb = stride * b;
    const double dx = hx[k], dy = hy[k], dz = hz[k], r2 = hr[k];
    const double xv = dx * (vx[sa] - vx[sb]) + dy * (vy[sa] - vy[sb]) + dz * (vz[sa] - vz[sb]);
    const std::uint64_t ida = static_cast<std::uint32_t>(HasIds ? id[a] : a);
    const std::uint64_t idb = static_cast<std::uint32_t>(HasIds ? id[b] : b);
    dpdPairValue<LinearWeight>(c, dx, dy, dz, r2, xv, ida, idb, gx[k], gy[k], gz[k], en[k],
                               vir[k]);
  }
}

template <bool LinearWeight>
void valuesScalar(const DpdPairConstants& c, const DpdPairBatch& p) {
  if (p.id)
    valuesScalarLayout<LinearWeight, true>(c, p);
  else
    valuesScalarLayout<LinearWeight, false>(c, p);
}

#if DPDCORE_HAVE_AVX512_PAIRS
// Eight pairs per pass, the scalar operations lane by lane (the hash's
// 64-bit multiplies with vpmullq, its int64 -> double with vcvtqq2pd).
template <bool LinearWeight>
__attribute__((target("avx512f,avx512vl,avx512dq"))) void valuesAvx512(
    const DpdPairConstants& c, const DpdPairBatch& p) {
  const __m512i key = _mm512_set1_epi64(static_cast<long long>(c.key));
  const __m512i golden = _mm512_set1_epi64(static_cast<long long>(CounterRng::golden));
  const __m512i mix1 = _mm512_set1_epi64(static_cast<long long>(0xbf58476d1ce4e5b9ULL));
  const __m512i mix2 = _mm512_set1_epi64(static_cast<long long>(0x94d049bb133111ebULL));
  const __m512d one = _mm512_set1_pd(1.0), zero = _mm512_setzero_pd();
  const __m256i izero = _mm256_setzero_si256();
  const __m256i stride = _mm256_set1_epi32(p.vStride);
  alignas(64) double ws[8];
  for (int k = 0; k < p.n; k += 8) {
    const int left = p.n - k;
    const __mmask8 in = left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1u);
    const __m256i ia = _mm256_maskz_loadu_epi32(in, p.a + k);
    const __m256i ib = _mm256_maskz_loadu_epi32(in, p.b + k);
    const __m256i va = _mm256_mullo_epi32(ia, stride), vb = _mm256_mullo_epi32(ib, stride);
    const __m512d dx = _mm512_maskz_loadu_pd(in, p.dx + k);
    const __m512d dy = _mm512_maskz_loadu_pd(in, p.dy + k);
    const __m512d dz = _mm512_maskz_loadu_pd(in, p.dz + k);
    const __m512d r2 = _mm512_maskz_loadu_pd(in, p.r2 + k);
#define DPDCORE_GATHER(base, idx) _mm512_mask_i32gather_pd(zero, in, idx, base, 8)
    const __m512d xv = _mm512_add_pd(
        _mm512_add_pd(_mm512_mul_pd(dx, _mm512_sub_pd(DPDCORE_GATHER(p.vx, va), DPDCORE_GATHER(p.vx, vb))),
                      _mm512_mul_pd(dy, _mm512_sub_pd(DPDCORE_GATHER(p.vy, va), DPDCORE_GATHER(p.vy, vb)))),
        _mm512_mul_pd(dz, _mm512_sub_pd(DPDCORE_GATHER(p.vz, va), DPDCORE_GATHER(p.vz, vb))));
#undef DPDCORE_GATHER
    // bits = splitMix64(key + golden (min(ida, idb) 2^32 + max(ida, idb)))
    const __m256i ida = p.id ? _mm256_mmask_i32gather_epi32(izero, in, ia, p.id, 4) : ia;
    const __m256i idb = p.id ? _mm256_mmask_i32gather_epi32(izero, in, ib, p.id, 4) : ib;
    const __m512i lo = _mm512_cvtepu32_epi64(_mm256_min_epi32(ida, idb));
    const __m512i hi = _mm512_cvtepu32_epi64(_mm256_max_epi32(ida, idb));
    __m512i z = _mm512_add_epi64(
        key, _mm512_mullo_epi64(golden, _mm512_or_si512(_mm512_slli_epi64(lo, 32), hi)));
    z = _mm512_mullo_epi64(_mm512_xor_si512(z, _mm512_srli_epi64(z, 30)), mix1);
    z = _mm512_mullo_epi64(_mm512_xor_si512(z, _mm512_srli_epi64(z, 27)), mix2);
    z = _mm512_xor_si512(z, _mm512_srli_epi64(z, 31));
    const __m512d xi = _mm512_mul_pd(_mm512_mul_pd(_mm512_cvtepi64_pd(z), _mm512_set1_pd(c.xiScale)),
                                     _mm512_set1_pd(c.xiScale2));
    const __m512d r = _mm512_sqrt_pd(r2);
    const __m512d invR =
        _mm512_maskz_div_pd(_mm512_cmp_pd_mask(r2, zero, _CMP_GT_OQ), one, r);
    const __m512d w = _mm512_sub_pd(one, _mm512_mul_pd(r, _mm512_set1_pd(c.invRc)));
    __m512d wR = w;
    if (!LinearWeight) {
      _mm512_store_pd(ws, w);
      for (int l = 0; l < 8 && l < left; ++l) ws[l] = std::pow(ws[l], c.wPower);
      wR = _mm512_load_pd(ws);
    }
    // (a w + wR (sigma xi - ((gamma wR) xv) invR)) invR
    const __m512d damp = _mm512_mul_pd(
        _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(c.gamma), wR), xv), invR);
    const __m512d fr = _mm512_mul_pd(
        _mm512_add_pd(
            _mm512_mul_pd(_mm512_set1_pd(c.a), w),
            _mm512_mul_pd(wR, _mm512_sub_pd(_mm512_mul_pd(_mm512_set1_pd(c.sigma), xi), damp))),
        invR);
    _mm512_mask_storeu_pd(p.gx + k, in, _mm512_mul_pd(fr, dx));
    _mm512_mask_storeu_pd(p.gy + k, in, _mm512_mul_pd(fr, dy));
    _mm512_mask_storeu_pd(p.gz + k, in, _mm512_mul_pd(fr, dz));
    _mm512_mask_storeu_pd(p.energy + k, in,
                          _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(c.halfARc), w), w));
    _mm512_mask_storeu_pd(p.virial + k, in, _mm512_mul_pd(fr, r2));
  }
}

#endif

}  // namespace

DpdPairValues dpdPairValuesScalar(bool linearWeight) {
  return linearWeight ? &valuesScalar<true> : &valuesScalar<false>;
}

DpdPairValues dpdPairValues(bool linearWeight) {
#if DPDCORE_HAVE_AVX512_PAIRS
  if (avx512Kernels()) return linearWeight ? &valuesAvx512<true> : &valuesAvx512<false>;
#endif
  return dpdPairValuesScalar(linearWeight);
}

}  // namespace dpd
