// Per-k arithmetic on the block-stored cavity field: the offset D(k) over many
// nodes and the cell-fraction volume, in one threaded pass each (the solver
// asks for them at every surrogate evaluation).
#pragma once

#include <cstdint>

namespace vessel {

// Row r of g (rows x nodes) from row slots[r] of d and inside (both stored by slot):
// g = inside ? (d - k/2) - k/2 : outside: the paper's D(k) = |d - k/2| - k/2 where d >= k/2,
// its sign (negative in the wall) nearer E.
void offset_values(const float* d, const bool* inside, const std::int64_t* slots, std::int64_t rows,
                   std::int64_t nodes, double k, float outside, int threads, float* g);

// Per row r of g: the sum over its nodes with own[j] && inside[slots[r]][j] of
// clip(1/2 + g / h, 0, 1), summed in node order, so the result does not depend on threads.
void cavity_fractions(const float* g, const bool* inside, const std::int64_t* slots, std::int64_t rows,
                      std::int64_t nodes, const bool* own, double h, int threads, double* out);

}  // namespace vessel
