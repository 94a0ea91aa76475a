#include "self_intersection.h"

#include "box_grid.h"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace vessel {

namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::int64_t,
                                                      CGAL::Box_intersection_d::ID_FROM_BOX_ADDRESS>;
using Pairs = std::vector<std::pair<std::int64_t, std::int64_t>>;

struct StopCollecting {};

// Marks `found` (see self_intersecting_pairs); a relaxed store: the flag only ever goes 0 -> 1.
void signal_found(std::uint8_t* found) {
  if (found) __atomic_store_n(found, std::uint8_t(1), __ATOMIC_RELAXED);
}

CGAL::Bbox_3 bbox_of(const Box& b) {
  return CGAL::Bbox_3(b.min_coord(0), b.min_coord(1), b.min_coord(2), b.max_coord(0), b.max_coord(1), b.max_coord(2));
}

// Each vertex's outgoing half-edges, bucketed by vertex: slots start[v] .. start[v + 1] hold
// the target t[c + 1] and the face of every corner c at v.
struct VertexStars {
  std::vector<std::int64_t> start, target, face_of;
};

// Chunks a parallel pass over n items is cut into (fixed: what each chunk finds does not
// depend on the thread count).
constexpr std::int64_t kChunks = 64;
std::int64_t chunk_begin(std::int64_t c, std::int64_t n) { return n * c / kChunks; }

// The checks building a Surface_mesh makes: indices in range, three distinct
// corners, no directed edge twice (vertex-bucketed, linear time, in parallel; the
// first fault in face order is reported, as a sequential pass would). Returns the buckets,
// each in face order.
VertexStars check_polygon_mesh(std::int64_t n_pts, TrianglesView tris, int threads) {
  VertexStars s;
  std::vector<std::int64_t>& start = s.start;
  start.assign(static_cast<std::size_t>(n_pts) + 1, 0);
  std::vector<std::int64_t> first_bad(kChunks, tris.n);
  parallel_for(kChunks, threads, 1, [&](std::int64_t c0, std::int64_t c1) {
    for (std::int64_t c = c0; c < c1; ++c)
      for (std::int64_t f = chunk_begin(c, tris.n); f < chunk_begin(c + 1, tris.n); ++f) {
        const std::int64_t* t = tris.data + 3 * f;
        bool bad = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
        for (int k = 0; k < 3; ++k) bad = bad || t[k] < 0 || t[k] >= n_pts;
        if (bad) {
          first_bad[static_cast<std::size_t>(c)] = f;
          break;
        }
        for (int k = 0; k < 3; ++k) __atomic_fetch_add(&start[static_cast<std::size_t>(t[k]) + 1], 1, __ATOMIC_RELAXED);
      }
  });
  const std::int64_t bad = *std::min_element(first_bad.begin(), first_bad.end());
  if (bad < tris.n) {
    const std::int64_t* t = tris.data + 3 * bad;
    for (int c = 0; c < 3; ++c)
      if (t[c] < 0 || t[c] >= n_pts)
        throw std::invalid_argument("triangle " + std::to_string(bad) + " references vertex " + std::to_string(t[c]) +
                                    " out of range");
    throw std::invalid_argument("triangle " + std::to_string(bad) + " repeats a vertex");
  }
  for (std::size_t v = 0; v < static_cast<std::size_t>(n_pts); ++v) start[v + 1] += start[v];
  std::vector<std::int64_t> fill(start.begin(), start.end() - 1);
  std::vector<std::int64_t>& target = s.target;
  std::vector<std::int64_t>& face_of = s.face_of;
  target.resize(static_cast<std::size_t>(3 * tris.n));
  face_of.resize(target.size());
  parallel_for(tris.n, threads, 1 << 16, [&](std::int64_t f0, std::int64_t f1) {
    for (std::int64_t f = f0; f < f1; ++f) {
      const std::int64_t* t = tris.data + 3 * f;
      for (int c = 0; c < 3; ++c) {
        const std::size_t slot = static_cast<std::size_t>(
            __atomic_fetch_add(&fill[static_cast<std::size_t>(t[c])], 1, __ATOMIC_RELAXED));
        target[slot] = t[(c + 1) % 3];
        face_of[slot] = f;
      }
    }
  });
  // Each bucket in face order (the threads filled it in any order), then its directed edges compared.
  std::vector<std::int64_t> first_fault(kChunks, n_pts);
  parallel_for(kChunks, threads, 1, [&](std::int64_t c0, std::int64_t c1) {
    std::vector<std::pair<std::int64_t, std::int64_t>> bucket;
    for (std::int64_t c = c0; c < c1; ++c)
      for (std::int64_t v = chunk_begin(c, n_pts); v < chunk_begin(c + 1, n_pts); ++v) {
        const std::int64_t b0 = start[static_cast<std::size_t>(v)], b1 = start[static_cast<std::size_t>(v) + 1];
        bucket.clear();
        for (std::int64_t i = b0; i < b1; ++i)
          bucket.emplace_back(face_of[static_cast<std::size_t>(i)], target[static_cast<std::size_t>(i)]);
        std::sort(bucket.begin(), bucket.end());
        bool fault = false;
        for (std::int64_t i = b0; i < b1; ++i) {
          face_of[static_cast<std::size_t>(i)] = bucket[static_cast<std::size_t>(i - b0)].first;
          target[static_cast<std::size_t>(i)] = bucket[static_cast<std::size_t>(i - b0)].second;
          for (std::int64_t j = b0; j < i && !fault; ++j) fault = target[static_cast<std::size_t>(j)] == target[static_cast<std::size_t>(i)];
        }
        if (fault && first_fault[static_cast<std::size_t>(c)] == n_pts) first_fault[static_cast<std::size_t>(c)] = v;
      }
  });
  const std::int64_t v = *std::min_element(first_fault.begin(), first_fault.end());
  if (v < n_pts)
    for (std::int64_t a = start[static_cast<std::size_t>(v)]; a < start[static_cast<std::size_t>(v) + 1]; ++a)
      for (std::int64_t b = a + 1; b < start[static_cast<std::size_t>(v) + 1]; ++b)
        if (target[static_cast<std::size_t>(a)] == target[static_cast<std::size_t>(b)])
          throw std::invalid_argument(
              "triangle " + std::to_string(std::max(face_of[static_cast<std::size_t>(a)], face_of[static_cast<std::size_t>(b)])) +
              " makes the mesh non-manifold (edge used twice in one direction)");
  return s;
}

// Whether the faces around vertex v provably meet one another only at v and along their
// shared edges: v's star is one closed fan whose projection onto a coordinate plane is an
// embedding. Every projected face (v, a, b) turns the same way (exact 2D orientations),
// the edges a -> b close up, and they wind around v exactly once (the crossings of a ray
// from v, counted exactly by comparing coordinates), so the faces' angular sectors tile
// the turn around v once and do not overlap. Each face projects one-to-one, so two faces
// of the fan share in 3D only what their projections share: v, or their common edge.
// Any pair of faces sharing such a vertex then passes PMP's tests below without them
// (on a dense scan most tested pairs are such neighbours). False when unsure: a boundary
// vertex, a fold, a projection at a steep angle; those pairs are tested as before.
bool fan_embedded(const std::vector<Point>& P, TrianglesView tris, const VertexStars& s, std::int64_t v) {
  const std::int64_t s0 = s.start[static_cast<std::size_t>(v)], s1 = s.start[static_cast<std::size_t>(v) + 1];
  if (s1 - s0 < 3 || s1 - s0 > 64) return false;
  auto third = [&](std::int64_t slot) {
    const std::int64_t* t = tris.data + 3 * s.face_of[static_cast<std::size_t>(slot)];
    const std::int64_t a = s.target[static_cast<std::size_t>(slot)];
    return t[0] != v && t[0] != a ? t[0] : (t[1] != v && t[1] != a ? t[1] : t[2]);
  };
  const Point& pv = P[static_cast<std::size_t>(v)];
  double n[3] = {0, 0, 0};
  for (std::int64_t i = s0; i < s1; ++i) {
    const K::Vector_3 c = CGAL::cross_product(P[static_cast<std::size_t>(s.target[static_cast<std::size_t>(i)])] - pv,
                                              P[static_cast<std::size_t>(third(i))] - pv);
    n[0] += c.x();
    n[1] += c.y();
    n[2] += c.z();
  }
  const double ax = std::abs(n[0]), ay = std::abs(n[1]), az = std::abs(n[2]);
  const int drop = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
  if (!(std::abs(n[drop]) > 0)) return false;
  // The same cyclic projections as Projected's: they keep the orientation seen from +axis.
  auto project = [drop](const Point& p) {
    return drop == 0 ? K::Point_2(p.y(), p.z()) : drop == 1 ? K::Point_2(p.z(), p.x()) : K::Point_2(p.x(), p.y());
  };
  const CGAL::Orientation turn = n[drop] > 0 ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
  const K::Point_2 q = project(pv);
  int crossings = 0;
  for (std::int64_t i = s0; i < s1; ++i) {
    std::int64_t a = s.target[static_cast<std::size_t>(i)], b = third(i);
    bool closes = false;  // b -> v is another face's v -> b: the fan goes on past this face
    for (std::int64_t j = s0; j < s1 && !closes; ++j) closes = s.target[static_cast<std::size_t>(j)] == b;
    if (!closes) return false;
    const K::Point_2 pa = project(P[static_cast<std::size_t>(a)]), pb = project(P[static_cast<std::size_t>(b)]);
    if (CGAL::orientation(q, pa, pb) != turn) return false;
    // Counter-clockwise from a to b: it crosses the ray from q along +first coordinate iff it goes up
    // across q's line (half-open, so each crossing counts once); clockwise fans are read backwards.
    const K::Point_2& lo = turn == CGAL::LEFT_TURN ? pa : pb;
    const K::Point_2& hi = turn == CGAL::LEFT_TURN ? pb : pa;
    if (lo.y() < q.y() && q.y() <= hi.y()) ++crossings;
  }
  return crossings == 1;
}

// fan_embedded for every vertex of a marked face (all vertices without a mask), in parallel.
std::vector<std::uint8_t> embedded_fans(const std::vector<Point>& P, TrianglesView tris, const VertexStars& s,
                                        const std::vector<bool>& tested, int threads) {
  const std::int64_t n = static_cast<std::int64_t>(P.size());
  std::vector<std::uint8_t> wanted(static_cast<std::size_t>(n), tested.empty() ? 1 : 0);
  if (!tested.empty())
    for (std::int64_t f = 0; f < tris.n; ++f)
      if (tested[static_cast<std::size_t>(f)])
        for (int c = 0; c < 3; ++c) wanted[static_cast<std::size_t>(tris.data[3 * f + c])] = 1;
  std::vector<std::uint8_t> ok(static_cast<std::size_t>(n), 0);
  parallel_for(n, threads, 1 << 14, [&](std::int64_t v0, std::int64_t v1) {
    for (std::int64_t v = v0; v < v1; ++v)
      if (wanted[static_cast<std::size_t>(v)]) ok[static_cast<std::size_t>(v)] = fan_embedded(P, tris, s, v) ? 1 : 0;
  });
  return ok;
}

// Projections of the two triangles onto the coordinate plane that t1 faces most.
// A point common to both triangles projects to a point common to both
// projections, so separated projections prove that the triangles do not meet
// (beyond the shared vertex, see below). The 2D orientations are exact and
// their static filters decide them even when the triangles are exactly
// coplanar, where the 3D tests need exact arithmetic (flat neighbours, as in a
// subdivided or CAD surface, are most pairs there).
struct Projected {
  K::Point_2 a[3], b[3];
  Projected(const Point* pa[3], const Point* pb[3]) {
    const K::Vector_3 n = CGAL::cross_product(*pa[1] - *pa[0], *pa[2] - *pa[0]);
    const double ax = std::abs(n.x()), ay = std::abs(n.y()), az = std::abs(n.z());
    const int drop = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
    auto project = [drop](const Point& p) {
      return drop == 0 ? K::Point_2(p.y(), p.z()) : drop == 1 ? K::Point_2(p.z(), p.x()) : K::Point_2(p.x(), p.y());
    };
    for (int i = 0; i < 3; ++i) {
      a[i] = project(*pa[i]);
      b[i] = project(*pb[i]);
    }
  }
};

// Whether the line p-q has r strictly on one side and all of `others` strictly on the other.
bool line_separates(const K::Point_2& p, const K::Point_2& q, const K::Point_2& r, const K::Point_2* others, int n) {
  const CGAL::Orientation side = CGAL::orientation(p, q, r);
  if (side == CGAL::COLLINEAR) return false;
  for (int i = 0; i < n; ++i)
    if (CGAL::orientation(p, q, others[i]) != -side) return false;
  return true;
}

// Triangles sharing only vertex a[i] = b[j] meet nowhere else when a line
// through it along one of the four edges there separates the projections: the
// triangle whose edge it is projects non-degenerately (its third vertex is off
// the line), so it is one-to-one under the projection, and a second common
// point would project onto the shared vertex.
bool projections_touch_only_at_shared_vertex(const Projected& pr, int i, int j) {
  const K::Point_2 &v = pr.a[i], &a1 = pr.a[(i + 1) % 3], &a2 = pr.a[(i + 2) % 3];
  const K::Point_2 &b1 = pr.b[(j + 1) % 3], &b2 = pr.b[(j + 2) % 3];
  const K::Point_2 bs[2] = {b1, b2}, as[2] = {a1, a2};
  return line_separates(v, a1, a2, bs, 2) || line_separates(v, a2, a1, bs, 2) ||
         line_separates(v, b1, b2, as, 2) || line_separates(v, b2, b1, as, 2);
}

// Separating-axis test on the edges of both projections (sufficient, exact).
bool projections_disjoint(const Projected& pr) {
  for (int e = 0; e < 3; ++e) {
    if (line_separates(pr.a[e], pr.a[(e + 1) % 3], pr.a[(e + 2) % 3], pr.b, 3)) return true;
    if (line_separates(pr.b[e], pr.b[(e + 1) % 3], pr.b[(e + 2) % 3], pr.a, 3)) return true;
  }
  return false;
}

// Whether the points lie strictly on one side of the plane through p, q, r.
bool strictly_one_side(const Point& p, const Point& q, const Point& r, const Point* pts[], int n) {
  const CGAL::Orientation first = CGAL::orientation(p, q, r, *pts[0]);
  if (first == CGAL::COPLANAR) return false;
  for (int i = 1; i < n; ++i)
    if (CGAL::orientation(p, q, r, *pts[i]) != first) return false;
  return true;
}

// PMP's do_faces_intersect on index triples: faces sharing an edge cross when
// coplanar and overlapping, faces sharing a vertex when an opposite side meets
// the other face, others when the triangles meet. Before CGAL's (slower,
// dynamically filtered) do_intersect, exact sufficient tests settle most pairs:
// separated projections, then points strictly on one side of a plane.
bool faces_cross(const Point* P, const std::uint8_t* fan_ok, const std::int64_t* a, const std::int64_t* b) {
  int sa[3], sb[3], shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) {
        sa[shared] = i;
        sb[shared] = j;
        ++shared;
      }
  // Neighbours around an embedded fan meet only at the shared vertex or edge (fan_embedded).
  if ((shared == 1 || shared == 2) && (fan_ok[a[sa[0]]] || (shared == 2 && fan_ok[a[sa[1]]]))) return false;
  if (shared >= 2) {
    const Point& p = P[a[sa[0]]];
    const Point& q = P[a[sa[1]]];
    const Point& r = P[a[3 - sa[0] - sa[1]]];
    const Point& s = shared == 3 ? r : P[b[3 - sb[0] - sb[1]]];
    // coplanar_orientation first: it is cheap, and when it is not POSITIVE the
    // answer is no whether or not the four points are coplanar (deciding exact
    // coplanarity of flat neighbours needs exact arithmetic).
    return CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE && CGAL::coplanar(p, q, r, s);
  }
  const Point* pa[3] = {&P[a[0]], &P[a[1]], &P[a[2]]};
  const Point* pb[3] = {&P[b[0]], &P[b[1]], &P[b[2]]};
  const Projected pr(pa, pb);
  const K::Triangle_3 ta(*pa[0], *pa[1], *pa[2]), tb(*pb[0], *pb[1], *pb[2]);
  if (shared == 1) {
    const int i = sa[0], j = sb[0];
    if (projections_touch_only_at_shared_vertex(pr, i, j)) return false;
    const Point* s1[2] = {pa[(i + 1) % 3], pa[(i + 2) % 3]};
    const Point* s2[2] = {pb[(j + 1) % 3], pb[(j + 2) % 3]};
    const bool s2_misses = strictly_one_side(*pa[0], *pa[1], *pa[2], s2, 2);
    const bool s1_misses = strictly_one_side(*pb[0], *pb[1], *pb[2], s1, 2);
    return (!s2_misses && CGAL::do_intersect(ta, K::Segment_3(*s2[0], *s2[1]))) ||
           (!s1_misses && CGAL::do_intersect(tb, K::Segment_3(*s1[0], *s1[1])));
  }
  if (projections_disjoint(pr)) return false;
  if (strictly_one_side(*pa[0], *pa[1], *pa[2], pb, 3) || strictly_one_side(*pb[0], *pb[1], *pb[2], pa, 3)) return false;
  return CGAL::do_intersect(ta, tb);
}

// Box pairs are buffered and tested in parallel, in buffer order, so the
// output does not depend on the thread count.
class PairTester {
 public:
  PairTester(const std::vector<Point>& pts, const std::vector<std::uint8_t>& fan_ok, TrianglesView tris,
             std::int64_t limit, int threads, std::uint8_t* found)
      : P_(pts.data()), fan_ok_(fan_ok.data()), tris_(tris), limit_(limit), threads_(threads), found_(found) {
    buffer_.reserve(kBuffer);
  }
  void add(std::int64_t f, std::int64_t g) {
    buffer_.emplace_back(std::min(f, g), std::max(f, g));
    if (buffer_.size() >= kBuffer) flush();
  }
  void flush() {
    const std::int64_t n = static_cast<std::int64_t>(buffer_.size());
    const int n_threads = std::max(1, std::min<int>(resolve_threads(threads_), static_cast<int>(n / 4096 + 1)));
    std::vector<Pairs> found(static_cast<std::size_t>(n_threads));
    parallel_for(n_threads, n_threads, 1, [&](std::int64_t t0, std::int64_t t1) {
      for (std::int64_t t = t0; t < t1; ++t) {
        Pairs& out = found[static_cast<std::size_t>(t)];
        for (std::int64_t i = n * t / n_threads; i < n * (t + 1) / n_threads; ++i) {
          const auto& pr = buffer_[static_cast<std::size_t>(i)];
          if (faces_cross(P_, fan_ok_, tris_.data + 3 * pr.first, tris_.data + 3 * pr.second)) {
            out.push_back(pr);
            signal_found(found_);
          }
        }
      }
    });
    for (auto& f : found) hits_.insert(hits_.end(), f.begin(), f.end());
    buffer_.clear();
    if (limit_ > 0 && static_cast<std::int64_t>(hits_.size()) >= limit_) throw StopCollecting{};
  }
  Pairs take() { return std::move(hits_); }

 private:
  static constexpr std::size_t kBuffer = std::size_t(1) << 20;
  const Point* P_;
  const std::uint8_t* fan_ok_;
  TrianglesView tris_;
  std::int64_t limit_;
  int threads_;
  std::uint8_t* found_;
  Pairs buffer_, hits_;
};

// The crossing pairs among many boxes, from a uniform grid (see box_grid.h) rather than
// CGAL's box_self_intersection_d: the same pairs of meeting closed boxes, found in time
// linear in the boxes for a scan's evenly sized triangles, and tested where found, on
// every thread. Boxes far larger than the mean (a cap, a flat bottom's long triangles)
// would span many cells: they meet each other by CGAL's box intersection and the others
// by a grid of their own.
template <class PairsWithin>
Pairs grid_self_pairs(const std::vector<const Box*>& boxes, const std::vector<Point>& P,
                      const std::vector<std::uint8_t>& fan_ok, TrianglesView tris, int threads,
                      PairsWithin pairs_within, std::uint8_t* found) {
  auto extent = [](const Box& b) {
    return std::max({b.max_coord(0) - b.min_coord(0), b.max_coord(1) - b.min_coord(1), b.max_coord(2) - b.min_coord(2)});
  };
  double mean = 0;
  for (const Box* x : boxes) mean += extent(*x);
  mean /= static_cast<double>(boxes.size());
  std::vector<const Box*> small, big;
  for (const Box* x : boxes) (extent(*x) > 8 * mean ? big : small).push_back(x);
  const int n_threads = resolve_threads(threads);
  std::vector<Pairs> hits(static_cast<std::size_t>(n_threads));
  auto test = [&](std::vector<Pairs>& out, int t, std::int64_t f, std::int64_t g) {
    const std::int64_t lo = std::min(f, g), hi = std::max(f, g);
    if (faces_cross(P.data(), fan_ok.data(), tris.data + 3 * lo, tris.data + 3 * hi)) {
      out[static_cast<std::size_t>(t)].emplace_back(lo, hi);
      signal_found(found);
    }
  };
  // Each of `queries` against the grid of `grid_boxes`, its pairs tested on the query's thread.
  auto scan = [&](const std::vector<const Box*>& grid_boxes, const std::vector<const Box*>& queries, bool same) {
    std::vector<CGAL::Bbox_3> b;
    b.reserve(grid_boxes.size());
    for (const Box* x : grid_boxes) b.push_back(bbox_of(*x));
    const BoxGrid grid(std::move(b));
    const std::int64_t nq = static_cast<std::int64_t>(queries.size());
    parallel_for(n_threads, n_threads, 1, [&](std::int64_t t0, std::int64_t t1) {
      for (std::int64_t t = t0; t < t1; ++t)
        for (std::int64_t j = nq * t / n_threads; j < nq * (t + 1) / n_threads; ++j) {
          const Box* y = queries[static_cast<std::size_t>(j)];
          // Within one set each pair meets twice (once from either box) and each box itself:
          // only the boxes before the query are met (on a 1.9 M-face shell 2.7 -> 2.1 s with the
          // grid's integer test of which cell reports a pair).
          grid.for_each_meeting_below(bbox_of(*y), same ? j : static_cast<std::int64_t>(grid_boxes.size()), [&](std::int64_t i) {
            test(hits, static_cast<int>(t), grid_boxes[static_cast<std::size_t>(i)]->info(), y->info());
          });
        }
    });
  };
  if (!small.empty()) scan(small, small, true);
  Pairs out;
  if (!big.empty()) {
    if (!small.empty()) scan(big, small, false);
    out = pairs_within(big, threads);
  }
  for (auto& h : hits) out.insert(out.end(), h.begin(), h.end());
  return out;
}

}  // namespace

std::vector<std::pair<std::int64_t, std::int64_t>> self_intersecting_pairs(PointsView pts, TrianglesView tris,
                                                                           const std::vector<bool>& tested,
                                                                           std::int64_t limit, int threads,
                                                                           std::uint8_t* found_flag) {
  if (!tested.empty() && static_cast<std::int64_t>(tested.size()) != tris.n)
    throw std::invalid_argument("the tested mask must have one entry per face");
  std::vector<Point> P;
  std::vector<std::uint8_t> fan_ok;
  {
    // The vertex buckets serve the check and the fans only (100 MB at 1.9 M faces): freed here.
    const VertexStars stars = check_polygon_mesh(pts.n, tris, threads);
    P.reserve(static_cast<std::size_t>(pts.n));
    for (std::int64_t i = 0; i < pts.n; ++i) {
      const double* p = pts.data + 3 * i;
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        throw std::invalid_argument("vertex " + std::to_string(i) + " is not finite");
      P.emplace_back(p[0], p[1], p[2]);
    }
    fan_ok = embedded_fans(P, tris, stars, tested, threads);
  }
  // Each face's box among the marked (tested) ones or the others, in face order, in two parallel
  // passes: what each chunk holds, then the boxes written where the counts place them.
  enum : std::uint8_t { kNoBox, kDegenerate, kMarked, kOther };
  std::vector<std::uint8_t> kind(static_cast<std::size_t>(tris.n));
  std::vector<std::int64_t> n_marked(kChunks + 1, 0), n_other(kChunks + 1, 0);
  parallel_for(kChunks, threads, 1, [&](std::int64_t c0, std::int64_t c1) {
    for (std::int64_t c = c0; c < c1; ++c)
      for (std::int64_t f = chunk_begin(c, tris.n); f < chunk_begin(c + 1, tris.n); ++f) {
        const std::int64_t* t = tris.data + 3 * f;
        const bool is_tested = tested.empty() || tested[static_cast<std::size_t>(f)];
        std::uint8_t& k = kind[static_cast<std::size_t>(f)];
        if (CGAL::collinear(P[t[0]], P[t[1]], P[t[2]])) {
          k = is_tested ? kDegenerate : kNoBox;  // as PMP: a degenerate face gets no box
        } else {
          k = is_tested ? kMarked : kOther;
          ++(is_tested ? n_marked : n_other)[static_cast<std::size_t>(c) + 1];
        }
      }
  });
  for (std::int64_t c = 0; c < kChunks; ++c) {
    n_marked[static_cast<std::size_t>(c) + 1] += n_marked[static_cast<std::size_t>(c)];
    n_other[static_cast<std::size_t>(c) + 1] += n_other[static_cast<std::size_t>(c)];
  }
  std::vector<Box> marked(static_cast<std::size_t>(n_marked[kChunks])), others(static_cast<std::size_t>(n_other[kChunks]));
  parallel_for(kChunks, threads, 1, [&](std::int64_t c0, std::int64_t c1) {
    for (std::int64_t c = c0; c < c1; ++c) {
      std::int64_t im = n_marked[static_cast<std::size_t>(c)], io = n_other[static_cast<std::size_t>(c)];
      for (std::int64_t f = chunk_begin(c, tris.n); f < chunk_begin(c + 1, tris.n); ++f) {
        const std::uint8_t k = kind[static_cast<std::size_t>(f)];
        if (k != kMarked && k != kOther) continue;
        const std::int64_t* t = tris.data + 3 * f;
        const Box box(P[t[0]].bbox() + P[t[1]].bbox() + P[t[2]].bbox(), f);
        if (k == kMarked)
          marked[static_cast<std::size_t>(im++)] = box;
        else
          others[static_cast<std::size_t>(io++)] = box;
      }
    }
  });
  Pairs degenerate;
  for (std::int64_t f = 0; f < tris.n; ++f)
    if (kind[static_cast<std::size_t>(f)] == kDegenerate) {
      degenerate.emplace_back(f, f);
      signal_found(found_flag);
    }
  std::vector<const Box*> a, b;
  a.reserve(marked.size());
  b.reserve(others.size());
  for (const Box& x : marked) a.push_back(&x);
  for (const Box& x : others) b.push_back(&x);

  const std::ptrdiff_t cutoff = 2000;  // PMP's
  // The box pairs one intersection reports, tested by a PairTester of their own.
  auto tested_pairs = [&](int test_threads, auto intersect) {
    PairTester tester(P, fan_ok, tris, limit, test_threads, found_flag);
    try {
      intersect([&](const Box* x, const Box* y) { tester.add(x->info(), y->info()); });
      tester.flush();
    } catch (const StopCollecting&) {
    }
    return tester.take();
  };
  auto pairs_within = [&](std::vector<const Box*>& boxes, int test_threads) {
    return tested_pairs(test_threads, [&](auto report) {
      CGAL::box_self_intersection_d<CGAL::Sequential_tag>(boxes.begin(), boxes.end(), report, cutoff);
    });
  };
  auto pairs_between = [&](std::vector<const Box*>& x, std::vector<const Box*>& y, int test_threads) {
    return tested_pairs(test_threads, [&](auto report) {
      if (!x.empty() && !y.empty())
        CGAL::box_intersection_d<CGAL::Sequential_tag>(x.begin(), x.end(), y.begin(), y.end(), report, cutoff);
    });
  };

  std::vector<Pairs> found{degenerate};
  // A large sequence is split at the median of its boxes' centres in x: the two halves
  // are intersected on two threads (the box intersection itself is sequential), then the
  // boxes reaching across the median against each other. The rule does not depend on the
  // thread count, so neither do the pairs found.
  constexpr std::size_t kSplitFrom = 50000;
  constexpr std::size_t kGridFrom = 100000;
  // Without a limit every pair is tested: a grid finds them fastest on a dense mesh.
  constexpr std::size_t kGridSelfFrom = 100000;
  const bool self_grid = limit == 0 && a.size() >= kGridSelfFrom;
  std::vector<const Box*> lo, hi;
  if (!self_grid && a.size() >= kSplitFrom) {
    std::vector<double> centre(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) centre[i] = a[i]->min_coord(0) + a[i]->max_coord(0);
    std::vector<double> order = centre;
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(order.size() / 2), order.end());
    const double median = order[order.size() / 2];
    for (std::size_t i = 0; i < a.size(); ++i) (centre[i] < median ? lo : hi).push_back(a[i]);
  }
  if (self_grid) {
    found.push_back(grid_self_pairs(a, P, fan_ok, tris, threads, pairs_within, found_flag));
  } else if (!lo.empty() && !hi.empty()) {
    double hi_min = std::numeric_limits<double>::infinity(), lo_max = -hi_min;
    for (const Box* x : hi) hi_min = std::min(hi_min, x->min_coord(0));
    for (const Box* x : lo) lo_max = std::max(lo_max, x->max_coord(0));
    std::vector<const Box*> lo_edge, hi_edge;
    for (const Box* x : lo)
      if (x->max_coord(0) >= hi_min) lo_edge.push_back(x);
    for (const Box* x : hi)
      if (x->min_coord(0) <= lo_max) hi_edge.push_back(x);
    // One half per thread (both on one when only one is asked for).
    Pairs halves[2];
    std::vector<const Box*>* half_boxes[2] = {&lo, &hi};
    parallel_for(2, threads, 1, [&](std::int64_t h0, std::int64_t h1) {
      for (std::int64_t h = h0; h < h1; ++h) halves[h] = pairs_within(*half_boxes[h], 1);
    });
    found.push_back(std::move(halves[0]));
    found.push_back(std::move(halves[1]));
    found.push_back(pairs_between(lo_edge, hi_edge, threads));
  } else {
    found.push_back(pairs_within(a, threads));
  }
  if (!b.empty()) {
    // Few marked faces among many (the new faces of a dense output, the caps of a dense hull):
    // a grid over the marked ones, the others scanned once, finds the same pairs as the
    // box intersection. When the limit stops it, which pairs were found first differs: then
    // the box intersection runs, as before.
    bool done = false;
    if (b.size() >= kGridFrom && a.size() * 16 <= b.size()) {
      std::vector<CGAL::Bbox_3> boxes;
      boxes.reserve(a.size());
      for (const Box* x : a) boxes.push_back(bbox_of(*x));
      const BoxGrid grid(std::move(boxes));
      const int n_threads = resolve_threads(threads);
      std::vector<Pairs> candidates(static_cast<std::size_t>(n_threads));
      const std::int64_t nb = static_cast<std::int64_t>(b.size());
      parallel_for(n_threads, n_threads, 1, [&](std::int64_t t0, std::int64_t t1) {
        for (std::int64_t t = t0; t < t1; ++t)
          for (std::int64_t j = nb * t / n_threads; j < nb * (t + 1) / n_threads; ++j) {
            const Box* y = b[static_cast<std::size_t>(j)];
            grid.for_each_meeting(bbox_of(*y), [&](std::int64_t i) {
              candidates[static_cast<std::size_t>(t)].emplace_back(a[static_cast<std::size_t>(i)]->info(), y->info());
            });
          }
      });
      bool stopped = false;
      Pairs part = [&] {
        PairTester tester(P, fan_ok, tris, limit, threads, found_flag);
        try {
          for (const auto& c : candidates)
            for (const auto& pr : c) tester.add(pr.first, pr.second);
          tester.flush();
        } catch (const StopCollecting&) {
          stopped = true;
        }
        return tester.take();
      }();
      if (!stopped) {
        found.push_back(std::move(part));
        done = true;
      }
    }
    if (!done) found.push_back(pairs_between(a, b, threads));
  }

  Pairs hits;
  for (auto& part : found) hits.insert(hits.end(), part.begin(), part.end());
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  if (limit > 0 && static_cast<std::int64_t>(hits.size()) > limit) hits.resize(static_cast<std::size_t>(limit));
  return hits;
}

namespace {

// Open-addressing hash set of indices (linear probing; no allocation per entry:
// std::unordered_map's nodes made this 20x slower on a million vertices).
class IndexTable {
 public:
  explicit IndexTable(std::size_t n) {
    std::size_t cap = 16;
    while (cap < 2 * n + 1) cap <<= 1;
    slots_.assign(cap, -1);
    mask_ = cap - 1;
  }
  // The slots and capacity mask, for in_order_prefetched.
  const std::int64_t* slots() const { return slots_.data(); }
  std::size_t mask() const { return mask_; }
  // The stored index equal to `key` under `same`, else stores `candidate` (when >= 0) and returns it / -1.
  template <class Same>
  std::int64_t find_or_insert(std::uint64_t hash, std::int64_t candidate, Same same) {
    for (std::size_t i = static_cast<std::size_t>(hash) & mask_;; i = (i + 1) & mask_) {
      const std::int64_t at = slots_[i];
      if (at < 0) {
        if (candidate >= 0) slots_[i] = candidate;
        return candidate;
      }
      if (same(at)) return at;
    }
  }

 private:
  std::vector<std::int64_t> slots_;
  std::size_t mask_ = 0;
};

std::array<std::uint64_t, 3> sorted3(std::int64_t a, std::int64_t b, std::int64_t c) {
  std::array<std::uint64_t, 3> t{static_cast<std::uint64_t>(a), static_cast<std::uint64_t>(b),
                                 static_cast<std::uint64_t>(c)};
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

std::vector<std::int64_t> triangles_also_in(PointsView m_pts, TrianglesView m_tris, PointsView s_pts, TrianglesView s_tris) {
  check_vertex_indices(m_tris, m_pts.n);
  check_vertex_indices(s_tris, s_pts.n);
  // Keys are recomputed from the arrays rather than copied: on a dense scan the copies
  // were ~200 MB of fresh memory, most of this function's time.
  auto same_point = [&](std::int64_t at, const std::array<std::uint64_t, 3>& key) {
    return coordinate_bits(s_pts.data + 3 * at) == key;
  };
  // S's vertices by position: duplicates of a position map to its first vertex.
  std::vector<std::int64_t> s_id(static_cast<std::size_t>(s_pts.n));
  IndexTable points(static_cast<std::size_t>(s_pts.n));
  auto s_point = [&](std::int64_t i) { return coordinate_bits(s_pts.data + 3 * i); };
  in_order_prefetched(0, s_pts.n, points.slots(), points.mask(), s_point, [&](std::int64_t i, const std::array<std::uint64_t, 3>& key) {
    s_id[static_cast<std::size_t>(i)] = points.find_or_insert(hash3(key), i, [&](std::int64_t at) { return same_point(at, key); });
  });
  // S's faces around each of its positions (compressed rows, in face order): a match is looked
  // up among the faces at one corner's position, not in a table of all faces (1.9 M random
  // inserts were half of this function's time).
  const std::size_t n_s = static_cast<std::size_t>(s_pts.n);
  std::vector<std::int64_t> start(n_s + 1, 0);
  for (std::int64_t i = 0; i < 3 * s_tris.n; ++i) ++start[static_cast<std::size_t>(s_id[static_cast<std::size_t>(s_tris.data[i])]) + 1];
  for (std::size_t i = 0; i < n_s; ++i) start[i + 1] += start[i];
  std::vector<std::int64_t> around(static_cast<std::size_t>(start[n_s]));
  {
    std::vector<std::int64_t> at(start.begin(), start.end() - 1);
    for (std::int64_t f = 0; f < s_tris.n; ++f)
      for (int c = 0; c < 3; ++c)
        around[static_cast<std::size_t>(at[static_cast<std::size_t>(s_id[static_cast<std::size_t>(s_tris.data[3 * f + c])])]++)] = f;
  }
  auto s_face = [&](std::int64_t f) {
    const std::int64_t* t = s_tris.data + 3 * f;
    return sorted3(s_id[static_cast<std::size_t>(t[0])], s_id[static_cast<std::size_t>(t[1])], s_id[static_cast<std::size_t>(t[2])]);
  };
  // The lookups below only read (candidate -1 inserts nothing): they run on every core, each
  // thread writing its own range of bytes.
  std::vector<std::int64_t> m_id(static_cast<std::size_t>(m_pts.n));
  parallel_for(m_pts.n, 0, 1 << 16, [&](std::int64_t i0, std::int64_t i1) {
    auto m_point = [&](std::int64_t i) { return coordinate_bits(m_pts.data + 3 * i); };
    in_order_prefetched(i0, i1, points.slots(), points.mask(), m_point, [&](std::int64_t i, const std::array<std::uint64_t, 3>& key) {
      m_id[static_cast<std::size_t>(i)] = points.find_or_insert(hash3(key), -1, [&](std::int64_t at) { return same_point(at, key); });
    });
  });
  std::vector<std::int64_t> out(static_cast<std::size_t>(m_tris.n), -1);
  parallel_for(m_tris.n, 0, 1 << 16, [&](std::int64_t f0, std::int64_t f1) {
    for (std::int64_t f = f0; f < f1; ++f) {
      const std::int64_t* t = m_tris.data + 3 * f;
      const std::int64_t a = m_id[static_cast<std::size_t>(t[0])], b = m_id[static_cast<std::size_t>(t[1])],
                         c = m_id[static_cast<std::size_t>(t[2])];
      if (a < 0 || b < 0 || c < 0 || a == b || b == c || a == c) continue;
      const auto key = sorted3(a, b, c);
      // The first S face with these corners (the one a table filled in face order keeps), among
      // the faces at the corner with the fewest (a fan's centre can have thousands).
      std::int64_t at = a;
      for (const std::int64_t x : {b, c})
        if (start[static_cast<std::size_t>(x) + 1] - start[static_cast<std::size_t>(x)] <
            start[static_cast<std::size_t>(at) + 1] - start[static_cast<std::size_t>(at)])
          at = x;
      for (std::int64_t k = start[static_cast<std::size_t>(at)]; k < start[static_cast<std::size_t>(at) + 1]; ++k)
        if (s_face(around[static_cast<std::size_t>(k)]) == key) {
          out[static_cast<std::size_t>(f)] = around[static_cast<std::size_t>(k)];
          break;
        }
    }
  });
  return out;
}

}  // namespace vessel
