// A uniform grid over a small set of boxes, for meeting them with a much larger set scanned once.
//
// CGAL::box_intersection_d sorts both sequences: for a few thousand boxes (a
// cavity, the caps, an output's new faces) against the ~2 M faces of a dense
// shell it spends seconds on boxes that lie nowhere near the small set. The
// grid answers each large box in time proportional to the small boxes around
// it, with the same closed-box test, so it finds exactly the same pairs.
#pragma once

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vessel {

class BoxGrid {
 public:
  explicit BoxGrid(std::vector<CGAL::Bbox_3> boxes) : boxes_(std::move(boxes)) {
    if (boxes_.empty()) return;
    bound_ = boxes_[0];
    double extent = 0;
    for (const auto& b : boxes_) {
      bound_ += b;
      extent += std::max({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()});
    }
    // Cells about twice a mean box: a box spans a few cells, a cell holds a few boxes
    // (coarser when that would make more cells than a few per box).
    double cell = 2 * extent / static_cast<double>(boxes_.size());
    const double span[3] = {bound_.xmax() - bound_.xmin(), bound_.ymax() - bound_.ymin(), bound_.zmax() - bound_.zmin()};
    const double max_cells = std::min(4.0 * static_cast<double>(boxes_.size()) + 4096.0, double(1 << 22));
    cell = std::max(cell, std::max({span[0], span[1], span[2]}) / 1024);
    if (!(cell > 0)) cell = 1;  // all boxes one point
    for (;;) {
      double cells = 1;
      for (int d = 0; d < 3; ++d) cells *= std::floor(span[d] / cell) + 1;
      if (cells <= max_cells) break;
      cell *= 1.25;
    }
    inv_cell_ = 1 / cell;
    for (int d = 0; d < 3; ++d) n_[d] = static_cast<std::int64_t>(std::floor(span[d] * inv_cell_)) + 1;
    start_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]) + 1, 0);
    for_each_cell_pass(start_, nullptr);
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(static_cast<std::size_t>(start_.back()));
    std::vector<std::int64_t> fill(start_.begin(), start_.end() - 1);
    for_each_cell_pass(fill, &items_);
    low_.resize(boxes_.size());
    for (std::size_t i = 0; i < boxes_.size(); ++i)
      for (int d = 0; d < 3; ++d) low_[i].c[d] = static_cast<std::int32_t>(cell_of(boxes_[i].min(d), d));
  }

  // Calls f(i) once for each box i of the grid whose closed box meets `q`.
  template <class F>
  void for_each_meeting(const CGAL::Bbox_3& q, F f) const {
    for_each_meeting_below(q, static_cast<std::int64_t>(boxes_.size()), f);
  }

  // The same for the boxes i < `below` only (a set against itself: each pair once, without
  // the box tests of the other half).
  template <class F>
  void for_each_meeting_below(const CGAL::Bbox_3& q, std::int64_t below, F f) const {
    if (boxes_.empty() || !meet(q, bound_)) return;
    std::int64_t lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = cell_of(std::max(q.min(d), bound_.min(d)), d);
      hi[d] = cell_of(std::min(q.max(d), bound_.max(d)), d);
    }
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
          const std::int64_t c = (x * n_[1] + y) * n_[2] + z;
          // A box first met in a lower cell along an axis (its low cell, or the query's, is below
          // this one) was reported there: a pair is reported in the cell of the low corner of the
          // boxes' common part, which both cover (cell_of is monotone), in integers.
          const bool first_x = x == lo[0], first_y = y == lo[1], first_z = z == lo[2];
          for (std::int64_t k = start_[static_cast<std::size_t>(c)]; k < start_[static_cast<std::size_t>(c) + 1]; ++k) {
            const std::int64_t i = items_[static_cast<std::size_t>(k)];
            if (i >= below) continue;
            const Cell& l = low_[static_cast<std::size_t>(i)];
            if ((!first_x && l.c[0] < x) || (!first_y && l.c[1] < y) || (!first_z && l.c[2] < z)) continue;
            if (meet(q, boxes_[static_cast<std::size_t>(i)])) f(i);
          }
        }
  }

  const CGAL::Bbox_3& bound() const { return bound_; }
  bool empty() const { return boxes_.empty(); }

  // Closed boxes meet (CGAL::Box_intersection_d's default, CLOSED topology).
  static bool meet(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) {
    for (int d = 0; d < 3; ++d)
      if (a.min(d) > b.max(d) || b.min(d) > a.max(d)) return false;
    return true;
  }

 private:
  std::int64_t cell_of(double x, int d) const {
    const double t = std::floor((x - bound_.min(d)) * inv_cell_);
    return std::min<std::int64_t>(std::max<std::int64_t>(static_cast<std::int64_t>(t), 0), n_[d] - 1);
  }
  // Counts (items == nullptr) or places each box into every cell it covers.
  void for_each_cell_pass(std::vector<std::int64_t>& slot, std::vector<std::int64_t>* items) const {
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      const CGAL::Bbox_3& b = boxes_[i];
      std::int64_t lo[3], hi[3];
      for (int d = 0; d < 3; ++d) {
        lo[d] = cell_of(b.min(d), d);
        hi[d] = cell_of(b.max(d), d);
      }
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
        for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
          for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
            const std::size_t c = static_cast<std::size_t>((x * n_[1] + y) * n_[2] + z);
            if (items)
              (*items)[static_cast<std::size_t>(slot[c]++)] = static_cast<std::int64_t>(i);
            else
              ++slot[c + 1];
          }
    }
  }

  struct Cell {
    std::int32_t c[3];
  };
  std::vector<CGAL::Bbox_3> boxes_;
  std::vector<Cell> low_;  // each box's low corner cell
  CGAL::Bbox_3 bound_;
  double inv_cell_ = 1;
  std::int64_t n_[3] = {1, 1, 1};
  std::vector<std::int64_t> start_, items_;
};

}  // namespace vessel
