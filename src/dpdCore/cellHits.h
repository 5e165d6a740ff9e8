// The distance filter of the cell list (cellList.h): which candidates of
// one particle lie within rc.
//
// Description
//     The candidates are a cell's block: the positions of the particles of
//     its stencil segments, each shifted by its segment's periodic image,
//     copied one after another (X, Y, Z). For the particle at xa, the
//     candidates m in [begin, end) with
//
//         d = xa - (X[m], Y[m], Z[m]),   (dx dx + dy dy) + dz dz < rc2
//
//     are hits; their block indices m are written in order to hm and their
//     number is returned. Every implementation does these IEEE operations
//     in this order (no FMA: libdpdCore is compiled with
//     -ffp-contract=off), so they find the same hits, bitwise; they differ
//     in speed only:
//     - scalar/SSE2 (every x86-64 CPU): two candidates at a time in lanes,
//       branch-free compaction (every candidate is written, hits advance n);
//     - AVX-512 (F, VL, DQ; chosen at run time, kernelChoice.h):
//       eight at a time, compressed into place with a mask.
//     hm must have room for end - begin + 8 entries.
//
// SourceFiles
//     cellHits.cpp
#ifndef DPDCORE_CELLHITS_H
#define DPDCORE_CELLHITS_H

namespace dpd {

using HitScan = int (*)(const double* X, const double* Y, const double* Z, int begin, int end,
                        double xa, double ya, double za, double rc2, int* hm);

// The fastest filter this CPU runs (checked once).
HitScan hitScan();

// The portable one, for tests that compare the two.
int hitScanPortable(const double* X, const double* Y, const double* Z, int begin, int end,
                    double xa, double ya, double za, double rc2, int* hm);

}  // namespace dpd

#endif
