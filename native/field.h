// Per-k arithmetic on the block-stored cavity field: the offset D(k) over many
// nodes and the cell-fraction volume, in one threaded pass each (the solver
// asks for them at every surrogate evaluation).
#pragma once

#include <cstdint>

namespace vessel {

// g[i] = inside[i] ? |d[i] - k/2| - k/2 : outside, for n values.
void offset_values(const float* d, const bool* inside, std::int64_t n, double k, float outside, int threads,
                   float* g);

// Per block (rows of `nodes` values): the sum over its nodes with own[j] && inside of
// clip(1/2 + g / h, 0, 1), summed in node order, so the result does not depend on threads.
void cavity_fractions(const float* g, const bool* inside, std::int64_t rows, std::int64_t nodes, const bool* own,
                      double h, int threads, double* out);

}  // namespace vessel
