#include "field.h"

#include <algorithm>
#include <cmath>

#include "mesh.h"  // parallel_for

namespace vessel {

void offset_values(const float* d, const bool* inside, const std::int64_t* slots, std::int64_t rows,
                   std::int64_t nodes, double k, float outside, int threads, float* g) {
  const float half = static_cast<float>(0.5 * k);
  parallel_for(rows, threads, 1024, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t r = begin; r < end; ++r) {
      const float* dr = d + slots[r] * nodes;
      const bool* ir = inside + slots[r] * nodes;
      float* gr = g + r * nodes;
      // D(k) = |D_E - k/2| - k/2 where D_E >= k/2 (to the bit); nearer E the
      // signed D_E - k instead: the same sign, but no spurious approach to zero at
      // E itself, which would add a cavity sliver along E to the cell fractions
      // and make them read D_E where it is only bounded. Both values, then a
      // select: no branch on the mask, so the loop vectorises.
      for (std::int64_t j = 0; j < nodes; ++j) {
        const float v = (dr[j] - half) - half;
        gr[j] = ir[j] ? v : outside;
      }
    }
  });
}

void cavity_fractions(const float* g, const bool* inside, const std::int64_t* slots, std::int64_t rows,
                      std::int64_t nodes, const bool* own, double h, int threads, double* out) {
  const double inv_h = 1.0 / h;
  parallel_for(rows, threads, 256, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t r = begin; r < end; ++r) {
      const float* gr = g + r * nodes;
      const bool* ir = inside + slots[r] * nodes;
      double sum = 0.0;
      for (std::int64_t j = 0; j < nodes; ++j) {
        const double f = std::clamp(0.5 + gr[j] * inv_h, 0.0, 1.0);
        sum += (own[j] && ir[j]) ? f : 0.0;
      }
      out[r] = sum;
    }
  });
}

}  // namespace vessel
