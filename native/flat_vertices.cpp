// Removal of flat vertices (see flat_vertices.h). Plain arrays, no CGAL type: the test of a
// vertex is local and cheap, and a dense surface has millions of them.
#include "flat_vertices.h"

#include <cmath>
#include <stdexcept>

namespace vessel {
namespace {

// Vertices with more faces are kept (a dense surface's vertices have about six).
constexpr int kMaxRing = 12;
// Stages of the tolerance (see remove_flat_vertices): tolerance / 4^(kStages - 1), ..., tolerance.
constexpr int kStages = 2;
// Sweeps of edge flips after each stage (see flip_edges).
constexpr int kFlipSweeps = 4;

struct V3 {
  double x, y, z;
};
inline V3 minus(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 cross(const V3& a, const V3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }
// Whether vertex x is a corner of triangle t.
inline bool has(const std::array<std::int64_t, 3>& t, std::int64_t x) { return t[0] == x || t[1] == x || t[2] == x; }

// Unit axes u, w of the plane normal to unit nz, with u x w = nz.
void plane_axes(const V3& nz, V3& u, V3& w) {
  const double ax = std::abs(nz.x), ay = std::abs(nz.y), az = std::abs(nz.z);
  const V3 axis = ax <= ay && ax <= az ? V3{1, 0, 0} : (ay <= az ? V3{0, 1, 0} : V3{0, 0, 1});
  u = cross(axis, nz);
  const double ul = std::sqrt(dot(u, u));
  u = {u.x / ul, u.y / ul, u.z / ul};
  w = cross(nz, u);
}

// A vertex that can go, with the triangles that fill its hole (corners: positions in its ring).
struct Candidate {
  std::int64_t groups[kMaxRing - 2];  // each new triangle's
  double error;  // the new faces' bound
  std::int32_t n, n_fan;
  std::int64_t ring[kMaxRing], fan[kMaxRing];
  std::uint8_t tris[(kMaxRing - 2) * 3];
};

// Vertices are removed in this many slabs of space at once (along the longest side, about as
// many vertices in each), each on one thread: a fixed count, so the result does not depend on
// the thread count. A vertex goes only with its whole fan in its slab, so the slabs never share a
// face that changes; every second pass shifts them by half a slab, so that a vertex at a slab's
// end is inside one the next time. (Vertex indices are no guide to space: a split mesh numbers
// each level's midpoints after the level before.)
constexpr std::int64_t kRanges = 8;
constexpr int kHistogramBins = 4096;
// Meshes of fewer faces are not split into slabs (see build_incidence).
constexpr std::int64_t kSplitFromFaces = 200000;

struct State {
  const double* pts;
  std::int64_t n_points;
  std::vector<std::array<std::int64_t, 3>> faces;
  std::vector<std::int64_t> groups;
  std::vector<double> errors;
  std::vector<std::uint8_t> alive;
  // Faces around each vertex at the pass's start (compressed rows).
  std::vector<std::int64_t> offsets, incident;
  // Faces made in the pass around each vertex: a list through their corners in the vertex's range
  // (h = 3 * face + corner, faces counted in that range; -1 ends it).
  std::vector<std::int64_t> head;
  std::vector<std::uint8_t> range_of;
  std::vector<std::vector<std::int64_t>> members;  // each slab's vertices, in index order
  int axis = 0;
  std::vector<double> cuts;  // 2 kRanges - 1 cuts along the axis: even passes use the odd-numbered ones
};

// The faces one range makes in a pass; face ids from faces.size() of the state's on are these.
struct Range {
  std::vector<std::array<std::int64_t, 3>> faces;
  std::vector<std::int64_t> groups;
  std::vector<double> errors;
  std::vector<std::uint8_t> alive;
  std::vector<std::int64_t> next_corner;
  std::int64_t removed = 0;
};

// The faces a range sees: the state's, then its own.
struct Faces {
  State& s;
  Range& r;
  std::int64_t start;
  const std::array<std::int64_t, 3>& face(std::int64_t f) const {
    return f < start ? s.faces[static_cast<std::size_t>(f)] : r.faces[static_cast<std::size_t>(f - start)];
  }
  std::int64_t group(std::int64_t f) const {
    return f < start ? s.groups[static_cast<std::size_t>(f)] : r.groups[static_cast<std::size_t>(f - start)];
  }
  double error(std::int64_t f) const {
    return f < start ? s.errors[static_cast<std::size_t>(f)] : r.errors[static_cast<std::size_t>(f - start)];
  }
  std::uint8_t& alive(std::int64_t f) const {
    return f < start ? s.alive[static_cast<std::size_t>(f)] : r.alive[static_cast<std::size_t>(f - start)];
  }
};

void build_incidence(State& s, std::int64_t pass) {
  s.offsets.assign(static_cast<std::size_t>(s.n_points) + 1, 0);
  for (const auto& t : s.faces)
    for (int c = 0; c < 3; ++c) ++s.offsets[static_cast<std::size_t>(t[c]) + 1];
  for (std::size_t i = 1; i < s.offsets.size(); ++i) s.offsets[i] += s.offsets[i - 1];
  s.incident.resize(static_cast<std::size_t>(s.offsets.back()));
  std::vector<std::int64_t> at(s.offsets.begin(), s.offsets.end() - 1);
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) s.incident[static_cast<std::size_t>(at[static_cast<std::size_t>(s.faces[f][c])]++)] = static_cast<std::int64_t>(f);
  s.alive.assign(s.faces.size(), 1);
  s.head.assign(static_cast<std::size_t>(s.n_points), -1);
  const std::int64_t n = s.n_points;
  s.range_of.resize(static_cast<std::size_t>(n));
  // A lighter mesh (what the first passes leave) is done in one range: with few vertices, a
  // slab is few rows of them thick, and most fans would cross a cut.
  const bool split = static_cast<std::int64_t>(s.faces.size()) >= kSplitFromFaces && !s.cuts.empty();
  const std::int64_t n_ranges = !split ? 1 : (pass % 2 ? kRanges + 1 : kRanges);
  s.members.assign(static_cast<std::size_t>(n_ranges), {});
  for (std::int64_t v = 0; v < n; ++v) {
    const double t = s.pts[3 * v + s.axis];
    std::int64_t r = 0;
    if (split)
      for (std::size_t c = pass % 2 ? 0 : 1; c < s.cuts.size(); c += 2) r += t >= s.cuts[c];
    s.range_of[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(r);
    if (s.offsets[static_cast<std::size_t>(v)] < s.offsets[static_cast<std::size_t>(v) + 1])
      s.members[static_cast<std::size_t>(r)].push_back(v);
  }
}

// Calls visit(face) for each live face around v (a vertex of the range's), until it returns
// false; false then. Dead faces are unlinked from v's list on the way (a vertex that many
// removals fill towards collects them).
template <class Visit>
bool each_face(const Faces& fs, std::int64_t v, Visit visit) {
  const State& s = fs.s;
  for (std::int64_t k = s.offsets[static_cast<std::size_t>(v)]; k < s.offsets[static_cast<std::size_t>(v) + 1]; ++k) {
    const std::int64_t f = s.incident[static_cast<std::size_t>(k)];
    if (s.alive[static_cast<std::size_t>(f)] && !visit(f)) return false;
  }
  std::int64_t* link = &fs.s.head[static_cast<std::size_t>(v)];
  while (*link >= 0) {
    const std::int64_t h = *link;
    const std::int64_t f = fs.start + h / 3;
    if (!fs.r.alive[static_cast<std::size_t>(h / 3)]) {
      *link = fs.r.next_corner[static_cast<std::size_t>(h)];
      continue;
    }
    if (!visit(f)) return false;
    link = &fs.r.next_corner[static_cast<std::size_t>(h)];
  }
  return true;
}

// Whether vertex v can go within `tolerance`; fills `out` when it can.
bool test_vertex(const Faces& fs, std::int64_t v, double tolerance, Candidate& out) {
  const State& s = fs.s;
  std::int64_t fan[kMaxRing];
  int n = 0;
  if (!each_face(fs, v, [&](std::int64_t f) {
        if (n == kMaxRing) return false;
        fan[n++] = f;
        return true;
      }))
    return false;
  if (n < 3) return false;
  std::int64_t from[kMaxRing], to[kMaxRing];
  double error = 0.0;
  for (int i = 0; i < n; ++i) {
    const std::int64_t f = fan[i];
    const auto& t = fs.face(f);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    error = std::max(error, fs.error(f));
    const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    from[i] = t[(c + 1) % 3];
    to[i] = t[(c + 2) % 3];
  }
  out.n_fan = n;
  std::copy(fan, fan + n, out.fan);
  // The faces around v, chained edge to edge into one cycle of n distinct vertices.
  // wedge[k]: the group of the face (v, ring[k], ring[k + 1]).
  bool used[kMaxRing] = {};
  std::int64_t* ring = out.ring;
  std::int64_t wedge[kMaxRing];
  ring[0] = from[0];
  wedge[0] = fs.group(fan[0]);
  used[0] = true;
  std::int64_t next = to[0];
  for (int k = 1; k < n; ++k) {
    int j = 0;
    while (j < n && (used[j] || from[j] != next)) ++j;
    if (j == n) return false;  // a boundary or a non-manifold vertex
    used[j] = true;
    ring[k] = next;
    wedge[k] = fs.group(fan[j]);
    next = to[j];
  }
  if (next != ring[0]) return false;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (ring[i] == ring[j]) return false;
  // One group, or two meeting along a line through v (ring[p] - v - ring[q]): then v may only
  // slide along that line, to ring[p] or ring[q], and each new triangle keeps its side's group.
  int sides[2] = {-1, -1}, changes = 0;
  for (int k = 0; k < n; ++k)
    if (wedge[k] != wedge[(k + n - 1) % n]) {
      if (changes == 2) return false;
      sides[changes++] = k;
    }
  if (!(error < tolerance)) return false;
  // Heights along a normal of the fan, positions in its plane (v at the origin): the fan's
  // area-weighted normal, else the mean of its faces' unit normals (where a few large faces, a
  // cap's fan, outweigh the small ones folded against them at v).
  const double* c = s.pts + 3 * v;
  V3 q[kMaxRing];
  for (int i = 0; i < n; ++i) q[i] = minus(s.pts + 3 * ring[i], c);
  V3 area_normal{0.0, 0.0, 0.0}, unit_normal{0.0, 0.0, 0.0};
  for (int i = 0; i < n; ++i) {
    const V3 a = cross(q[i], q[(i + 1) % n]);
    const double l = std::sqrt(dot(a, a));
    area_normal = {area_normal.x + a.x, area_normal.y + a.y, area_normal.z + a.z};
    if (l > 0.0) unit_normal = {unit_normal.x + a.x / l, unit_normal.y + a.y / l, unit_normal.z + a.z / l};
  }
  double x[kMaxRing], y[kMaxRing], h[kMaxRing], eps = 0.0;
  // Whether the fan is a graph over the plane normal to `normal` (then x, y, h, eps are set):
  // each old face turns counter-clockwise about v, and the ring winds around it once (it crosses
  // the ray from v along +u upwards exactly once).
  auto graph_over = [&](const V3& normal) {
    const double length = std::sqrt(dot(normal, normal));
    if (!(length > 0.0) || !std::isfinite(length)) return false;
    const V3 nz{normal.x / length, normal.y / length, normal.z / length};
    V3 u, w;
    plane_axes(nz, u, w);
    double r2 = 0.0;
    for (int i = 0; i < n; ++i) {
      x[i] = dot(q[i], u);
      y[i] = dot(q[i], w);
      h[i] = dot(q[i], nz);
      r2 = std::max(r2, x[i] * x[i] + y[i] * y[i]);
    }
    // Twice a triangle's area must exceed this to count as turning (a margin for rounding).
    eps = 1e-9 * r2;
    int crossings = 0;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      if (!(cross2(x[i], y[i], x[j], y[j]) > eps)) return false;
      if (y[i] < 0.0 && y[j] >= 0.0) ++crossings;
    }
    return crossings == 1;
  };
  // On a group line the two sides are weighed alike: their normals' bisector is within 90 degrees
  // of both unless the surface folds flat onto itself there (a flat patch's cap fan, raised off it).
  V3 sides_normal{0.0, 0.0, 0.0};
  if (changes == 2) {
    V3 side[2] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    for (int i = 0; i < n; ++i) {
      const V3 a = cross(q[i], q[(i + 1) % n]);
      V3& sum = side[wedge[i] == wedge[sides[0]] ? 0 : 1];
      sum = {sum.x + a.x, sum.y + a.y, sum.z + a.z};
    }
    for (const V3& t : side) {
      const double l = std::sqrt(dot(t, t));
      if (l > 0.0) sides_normal = {sides_normal.x + t.x / l, sides_normal.y + t.y / l, sides_normal.z + t.z / l};
    }
  }
  if (!graph_over(area_normal) && !(changes == 2 && graph_over(sides_normal)) && !graph_over(unit_normal)) return false;
  // The hole filled by a fan from one of its corners k (the collapse of v's edge to it), where
  // that fan turns counter-clockwise throughout: its triangles' signed areas count each point of
  // the hole once, so with none negative they tile it, another graph over the same polygon. The
  // two graphs' height difference is linear on each cell of their overlay, so its largest size
  // is at v or where an old edge from v crosses a new edge from k; that bounds the distance of
  // each point of either surface to the other. The corner with the smallest bound is taken,
  // among nearly equal ones the one with the best worst-shaped triangle.
  const double budget = tolerance - error;
  // Nearly equal bounds (a flat fan's differ by rounding only) are told apart by shape.
  const double slack = 0.05 * budget;
  double best_error = budget, best_area = 0.0, best_l2 = 1.0;
  int apex = -1;
  for (int k = 0; k < n; ++k) {
    if (changes == 2 && k != sides[0] && k != sides[1]) continue;
    // The groups' line moves from ring[p] - v - ring[q] to ring[p] - ring[q]: by v's distance
    // to that segment, which a group's part of the surface may move on top of the rest.
    double width = 0.0;
    if (changes == 2) {
      const V3 e = minus(s.pts + 3 * ring[k == sides[0] ? sides[1] : sides[0]], s.pts + 3 * ring[k]);
      const V3 r = {-q[k].x, -q[k].y, -q[k].z};  // v - ring[k]
      const double ee = dot(e, e), along = ee > 0.0 ? std::min(1.0, std::max(0.0, dot(r, e) / ee)) : 0.0;
      const V3 off{r.x - along * e.x, r.y - along * e.y, r.z - along * e.z};
      width = std::sqrt(dot(off, off));
    }
    const double limit = (apex < 0 ? budget : std::min(budget, best_error + slack)) - width;
    double min_area = 1.0, min_l2 = 0.0;  // shapes as fractions area / l2; this is +infinity
    double deviation = -1.0;
    bool turns = true;
    for (int i = (k + 1) % n, j = (k + 2) % n; j != k; i = j, j = (j + 1) % n) {
      const double ux = x[i] - x[k], uy = y[i] - y[k], vx = x[j] - x[k], vy = y[j] - y[k];
      const double area = cross2(ux, uy, vx, vy);
      if (!(area > eps)) {
        turns = false;
        break;
      }
      const double l2 = ux * ux + uy * uy + vx * vx + vy * vy + (x[j] - x[i]) * (x[j] - x[i]) + (y[j] - y[i]) * (y[j] - y[i]);
      if (area * min_l2 < min_area * l2) {
        min_area = area;
        min_l2 = l2;
      }
      // v (the origin) in this triangle: the new height there, barycentrically.
      const double bk = cross2(x[i], y[i], x[j], y[j]), bi = cross2(x[j], y[j], x[k], y[k]),
                   bj = cross2(x[k], y[k], x[i], y[i]);
      if (bk >= -eps && bi >= -eps && bj >= -eps)
        deviation = std::max(deviation, std::abs((bk * h[k] + bi * h[i] + bj * h[j]) / area));
    }
    if (!turns || !(deviation >= 0.0) || !(deviation <= limit)) continue;
    // Old edges v-r_m against new edges k-r_j (j not next to k): p = t x_m = x_k + s (x_j - x_k).
    for (int j = (k + 2) % n; j != (k + n - 1) % n && deviation <= limit; j = (j + 1) % n) {
      const double dx = x[j] - x[k], dy = y[j] - y[k];
      for (int m = 0; m < n; ++m) {
        if (m == k || m == j) continue;
        // t = nt / den and s = ns / den, both strictly inside (0, 1), tested before dividing.
        double den = cross2(x[m], y[m], dx, dy), nt = cross2(x[k], y[k], dx, dy), ns = cross2(x[k], y[k], x[m], y[m]);
        if (den < 0.0) {
          den = -den;
          nt = -nt;
          ns = -ns;
        }
        if (!(nt > 0.0 && nt < den && ns > 0.0 && ns < den)) continue;
        const double t = nt / den, s = ns / den;
        deviation = std::max(deviation, std::abs(t * h[m] - (h[k] + s * (h[j] - h[k]))));
      }
    }
    if (!(deviation <= limit)) continue;
    deviation += width;
    const bool better = apex < 0 || deviation < best_error - slack || min_area * best_l2 > best_area * min_l2;
    if (better) {
      best_error = deviation;
      best_area = min_area;
      best_l2 = min_l2;
      apex = k;
    }
  }
  if (apex < 0) return false;
  int t = 0;
  for (int i = (apex + 1) % n, j = (apex + 2) % n; j != apex; i = j, j = (j + 1) % n, ++t) {
    out.tris[3 * t] = static_cast<std::uint8_t>(apex);
    out.tris[3 * t + 1] = static_cast<std::uint8_t>(i);
    out.tris[3 * t + 2] = static_cast<std::uint8_t>(j);
    out.groups[t] = wedge[i];  // the side of its old ring edge (i, j)
  }
  const double bound = error + best_error;
  out.error = bound;
  out.n = n;
  return true;
}

// One pass over the vertices, each range in index order (the ranges in parallel): each vertex
// marked `open` is tested on its fan as it stands and removed when it can go. Leaves `open`
// marking the vertices whose fans changed after their test, whose filling met an edge, or whose
// fan left their range: a vertex that failed with its fan as it is fails again.
std::int64_t remove_pass(State& s, double tolerance, std::vector<std::uint8_t>& open, std::int64_t pass, int threads) {
  build_incidence(s, pass);
  const std::int64_t start = static_cast<std::int64_t>(s.faces.size());
  const std::int64_t n_ranges = static_cast<std::int64_t>(s.members.size());
  std::vector<Range> ranges(static_cast<std::size_t>(n_ranges));
  parallel_for(n_ranges, threads, 1, [&](std::int64_t r0, std::int64_t r1) {
    for (std::int64_t r = r0; r < r1; ++r) {
      Range& range = ranges[static_cast<std::size_t>(r)];
      const Faces fs{s, range, start};
      // Whether the mesh as it stands has the edge (a, b); a is the range's.
      auto adjacent = [&](std::int64_t a, std::int64_t b) {
        return !each_face(fs, a, [&](std::int64_t f) { return !has(fs.face(f), b); });
      };
      Candidate cand;
      for (const std::int64_t v : s.members[static_cast<std::size_t>(r)]) {
        if (!open[static_cast<std::size_t>(v)]) continue;
        open[static_cast<std::size_t>(v)] = 0;
        if (!test_vertex(fs, v, tolerance, cand)) continue;
        const int n = cand.n, n_tris = n - 2;
        bool inside = true;  // the whole fan in the range (its faces are then the range's alone)
        for (int i = 0; i < n && inside; ++i) inside = s.range_of[static_cast<std::size_t>(cand.ring[i])] == r;
        // No filling edge is an edge already (that would join three faces); a valence-3 vertex's
        // filling is one triangle, which must not be a face already (the one behind it on a tetrahedron).
        bool fresh = inside && !(n == 3 && !each_face(fs, cand.ring[0], [&](std::int64_t f) {
                                   const auto& t = fs.face(f);
                                   return !(has(t, cand.ring[1]) && has(t, cand.ring[2]));
                                 }));
        for (int t = 0; t < n_tris && fresh; ++t)
          for (int k = 0; k < 3 && fresh; ++k) {
            const int i = cand.tris[3 * t + k], j = cand.tris[3 * t + (k + 1) % 3];
            if ((i + 1) % n == j || (j + 1) % n == i) continue;  // a ring edge
            if (i < j && adjacent(cand.ring[i], cand.ring[j])) fresh = false;
          }
        if (!fresh) {
          open[static_cast<std::size_t>(v)] = 1;  // tried again next pass
          continue;
        }
        for (int k = 0; k < cand.n_fan; ++k) fs.alive(cand.fan[k]) = 0;
        for (int t = 0; t < n_tris; ++t) {
          const std::array<std::int64_t, 3> tri{cand.ring[cand.tris[3 * t]], cand.ring[cand.tris[3 * t + 1]],
                                                cand.ring[cand.tris[3 * t + 2]]};
          const std::int64_t id = static_cast<std::int64_t>(range.faces.size());
          range.faces.push_back(tri);
          range.groups.push_back(cand.groups[t]);
          range.errors.push_back(cand.error);
          range.alive.push_back(1);
          for (int k = 0; k < 3; ++k) {
            range.next_corner.push_back(s.head[static_cast<std::size_t>(tri[k])]);
            s.head[static_cast<std::size_t>(tri[k])] = 3 * id + k;
          }
        }
        // Its neighbours' fans changed: tested again, later in this pass or in the next.
        for (int i = 0; i < n; ++i) open[static_cast<std::size_t>(cand.ring[i])] = 1;
        ++range.removed;
      }
    }
  });
  std::int64_t removed = 0;
  std::size_t kept = 0;
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    if (s.alive[f]) {
      s.faces[kept] = s.faces[f];
      s.groups[kept] = s.groups[f];
      s.errors[kept] = s.errors[f];
      ++kept;
    }
  s.faces.resize(kept);
  s.groups.resize(kept);
  s.errors.resize(kept);
  for (const Range& range : ranges) {
    removed += range.removed;
    for (std::size_t f = 0; f < range.faces.size(); ++f)
      if (range.alive[f]) {
        s.faces.push_back(range.faces[f]);
        s.groups.push_back(range.groups[f]);
        s.errors.push_back(range.errors[f]);
      }
  }
  return removed;
}

// Removals leave fans of long triangles around the corners they collapsed to (a flat floor's
// vertices all to a few): the AABB trees of such a proxy answer distance queries slower (the
// constraint and isosurface stages, whose fields query it most, took 1.9x and 1.6x as long).
// Sweeps over the edges flip the diagonal of two faces of one group where the pair's quad is a
// graph over its plane, convex, and the flip makes its worse triangle markedly better shaped,
// within the budget: the two diagonals' height difference where they cross bounds the distance
// between the two pairs (their difference is linear on the four cells between the diagonals).
void flip_edges(State& s, double tolerance, int sweeps) {
  const std::size_t nv = static_cast<std::size_t>(s.n_points);
  // Faces around each vertex, with room for a few more (a flip gives two vertices a face each).
  constexpr std::int64_t kRoom = 6;
  std::vector<std::int64_t> start(nv + 1, 0), count(nv, 0);
  for (const auto& t : s.faces)
    for (int c = 0; c < 3; ++c) ++count[static_cast<std::size_t>(t[c])];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] = start[v] + count[v] + (count[v] ? kRoom : 0);
  std::vector<std::int64_t> around(static_cast<std::size_t>(start[nv]));
  std::fill(count.begin(), count.end(), 0);
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const std::size_t v = static_cast<std::size_t>(s.faces[f][c]);
      around[static_cast<std::size_t>(start[v] + count[v]++)] = static_cast<std::int64_t>(f);
    }
  auto drop = [&](std::int64_t v, std::int64_t f) {
    const std::size_t i = static_cast<std::size_t>(v);
    for (std::int64_t k = start[i]; k < start[i] + count[i]; ++k)
      if (around[static_cast<std::size_t>(k)] == f) {
        around[static_cast<std::size_t>(k)] = around[static_cast<std::size_t>(start[i] + --count[i])];
        return;
      }
  };
  auto quality = [](double x0, double y0, double x1, double y1, double x2, double y2, double& area, double& l2) {
    area = cross2(x1 - x0, y1 - y0, x2 - x0, y2 - y0);
    l2 = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1) +
         (x0 - x2) * (x0 - x2) + (y0 - y2) * (y0 - y2);
  };
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    std::int64_t flips = 0;
    for (std::size_t f = 0; f < s.faces.size(); ++f)
      for (int e = 0; e < 3; ++e) {
        const auto t1 = s.faces[f];
        const std::int64_t a = t1[e], b = t1[(e + 1) % 3], c = t1[(e + 2) % 3];
        // The one other face on edge a-b, wound b -> a.
        std::int64_t g = -1, others = 0;
        const std::size_t ia = static_cast<std::size_t>(a);
        for (std::int64_t k = start[ia]; k < start[ia] + count[ia]; ++k) {
          const std::int64_t h = around[static_cast<std::size_t>(k)];
          if (h != static_cast<std::int64_t>(f) && has(s.faces[static_cast<std::size_t>(h)], b)) {
            g = h;
            ++others;
          }
        }
        if (others != 1 || s.groups[static_cast<std::size_t>(g)] != s.groups[f]) continue;
        const auto& t2 = s.faces[static_cast<std::size_t>(g)];
        const int ka = t2[0] == a ? 0 : (t2[1] == a ? 1 : 2);
        if (t2[(ka + 2) % 3] != b) continue;  // not wound b -> a
        const std::int64_t d = t2[(ka + 1) % 3];
        if (d == c || has(s.faces[f], d)) continue;
        const std::size_t ic = static_cast<std::size_t>(c), id = static_cast<std::size_t>(d);
        if (count[ic] == start[ic + 1] - start[ic] || count[id] == start[id + 1] - start[id]) continue;  // no room
        bool joined = false;  // c-d an edge already
        for (std::int64_t k = start[ic]; k < start[ic] + count[ic] && !joined; ++k)
          joined = has(s.faces[static_cast<std::size_t>(around[static_cast<std::size_t>(k)])], d);
        if (joined) continue;
        const double* pa = s.pts + 3 * a;
        const V3 qb = minus(s.pts + 3 * b, pa), qc = minus(s.pts + 3 * c, pa), qd = minus(s.pts + 3 * d, pa);
        const V3 n1 = cross(qb, qc), n2 = cross(qd, qb);
        V3 nz{n1.x + n2.x, n1.y + n2.y, n1.z + n2.z};
        const double length = std::sqrt(dot(nz, nz));
        if (!(length > 0.0) || !std::isfinite(length)) continue;
        nz = {nz.x / length, nz.y / length, nz.z / length};
        V3 u, w;
        plane_axes(nz, u, w);
        const double xb = dot(qb, u), yb = dot(qb, w), xc = dot(qc, u), yc = dot(qc, w), xd = dot(qd, u), yd = dot(qd, w);
        const double hb = dot(qb, nz), hc = dot(qc, nz), hd = dot(qd, nz);
        const double eps = 1e-9 * std::max({xb * xb + yb * yb, xc * xc + yc * yc, xd * xd + yd * yd});
        double a1, l1, a2, l2, a3, l3, a4, l4;
        quality(0, 0, xb, yb, xc, yc, a1, l1);    // (a, b, c)
        quality(xb, yb, 0, 0, xd, yd, a2, l2);    // (b, a, d)
        quality(0, 0, xd, yd, xc, yc, a3, l3);    // (a, d, c)
        quality(xd, yd, xb, yb, xc, yc, a4, l4);  // (d, b, c)
        if (!(a1 > eps && a2 > eps && a3 > eps && a4 > eps)) continue;  // not a convex graph both ways
        // Worse shape before and after, as fractions; flip only for a clear gain (no cycling).
        const bool first_worse = a1 * l2 < a2 * l1;
        const double old_a = first_worse ? a1 : a2, old_l = first_worse ? l1 : l2;
        const bool third_worse = a3 * l4 < a4 * l3;
        const double new_a = third_worse ? a3 : a4, new_l = third_worse ? l3 : l4;
        if (!(new_a * old_l > 1.2 * old_a * new_l)) continue;
        // Where a-b (p = t b) crosses c-d (p = c + r (d - c)).
        const double dx = xd - xc, dy = yd - yc, den = cross2(xb, yb, dx, dy);
        if (den == 0.0) continue;
        const double tt = cross2(xc, yc, dx, dy) / den, r = cross2(xc, yc, xb, yb) / den;
        const double error = std::max(s.errors[f], s.errors[static_cast<std::size_t>(g)]) +
                             std::abs(tt * hb - (hc + r * (hd - hc)));
        if (!(error <= tolerance)) continue;
        s.faces[f] = {a, d, c};
        s.faces[static_cast<std::size_t>(g)] = {d, b, c};
        s.errors[f] = s.errors[static_cast<std::size_t>(g)] = error;
        drop(a, g);
        drop(b, static_cast<std::int64_t>(f));
        around[static_cast<std::size_t>(start[ic] + count[ic]++)] = g;
        around[static_cast<std::size_t>(start[id] + count[id]++)] = static_cast<std::int64_t>(f);
        ++flips;
      }
    if (flips == 0) break;
  }
}

}  // namespace

FlatRemoval remove_flat_vertices(PointsView pts, TrianglesView tris, const std::int64_t* groups, double tolerance,
                                 int max_passes, int threads, bool flips_between_stages) {
  check_vertex_indices(tris, pts.n);
  State s;
  s.pts = pts.data;
  s.n_points = pts.n;
  s.faces.resize(static_cast<std::size_t>(tris.n));
  std::memcpy(s.faces.data(), tris.data, sizeof(std::int64_t) * 3 * static_cast<std::size_t>(tris.n));
  s.groups.assign(static_cast<std::size_t>(tris.n), 0);
  if (groups != nullptr) std::copy(groups, groups + tris.n, s.groups.begin());
  s.errors.assign(static_cast<std::size_t>(tris.n), 0.0);
  // The slabs' cuts: quantiles of the vertices along the longest side, from a histogram.
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (std::int64_t i = 0; i < 3 * tris.n; ++i) {
    const double* p = pts.data + 3 * tris.data[i];
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  }
  for (int c = 1; c < 3; ++c)
    if (hi[c] - lo[c] > hi[s.axis] - lo[s.axis]) s.axis = c;
  if (tris.n > 0 && std::isfinite(hi[s.axis] - lo[s.axis])) {
    const double lo_a = lo[s.axis], width = std::max(hi[s.axis] - lo_a, 1e-300);
    std::vector<std::int64_t> counts(kHistogramBins, 0);
    for (std::int64_t v = 0; v < pts.n; ++v) {
      const double t = (pts.data[3 * v + s.axis] - lo_a) / width;
      if (t >= 0.0 && t <= 1.0) ++counts[std::min<std::size_t>(kHistogramBins - 1, static_cast<std::size_t>(t * kHistogramBins))];
    }
    std::int64_t total = 0, seen = 0;
    for (auto k : counts) total += k;
    std::size_t bin = 0;
    for (std::int64_t q = 1; q < 2 * kRanges; ++q) {
      while (bin < counts.size() && seen + counts[bin] < total * q / (2 * kRanges)) seen += counts[bin++];
      s.cuts.push_back(lo_a + width * static_cast<double>(bin) / kHistogramBins);
    }
  }
  FlatRemoval out;
  // The tolerance is spent in stages, a quarter of it, then all of it: removals of nearly flat
  // vertices first, so that curved regions' removals do not use up the budget of faces that flat
  // ones would have merged at no cost (a 1.6 M-face hull: 113 k faces in one stage, 46 k in two).
  std::int64_t remaining = pts.n;
  std::vector<std::uint8_t> open(static_cast<std::size_t>(pts.n), 1);
  for (int stage = kStages - 1; stage >= 0 && tolerance > 0.0; --stage) {
    const double budget = std::ldexp(tolerance, -2 * stage);
    if (stage != kStages - 1) std::fill(open.begin(), open.end(), 1);  // a larger budget: every vertex may go now
    for (int pass = 0; pass < max_passes; ++pass) {
      const std::int64_t removed = remove_pass(s, budget, open, out.passes, threads);
      ++out.passes;
      remaining -= removed;
      if (removed < std::max<std::int64_t>(1, remaining / 100)) break;
    }
    // Serial: on a smoothed rough hull the flips between stages took 0.43 of 1.2 s and left more
    // faces after the last stage (91.1 k against 90.2 k without them).
    if (stage == 0 || flips_between_stages) flip_edges(s, budget, kFlipSweeps);
  }
  std::vector<std::int64_t> index(static_cast<std::size_t>(pts.n), -1);
  for (const auto& t : s.faces)
    for (int c = 0; c < 3; ++c) index[static_cast<std::size_t>(t[c])] = 0;
  for (std::int64_t v = 0; v < pts.n; ++v)
    if (index[static_cast<std::size_t>(v)] == 0) {
      index[static_cast<std::size_t>(v)] = static_cast<std::int64_t>(out.mesh.points.size());
      out.mesh.points.push_back({pts.data[3 * v], pts.data[3 * v + 1], pts.data[3 * v + 2]});
      out.mesh.point_source.push_back(v);
    }
  out.mesh.triangles.reserve(s.faces.size());
  for (const auto& t : s.faces)
    out.mesh.triangles.push_back({index[static_cast<std::size_t>(t[0])], index[static_cast<std::size_t>(t[1])],
                                  index[static_cast<std::size_t>(t[2])]});
  for (double e : s.errors) out.max_error = std::max(out.max_error, e);
  out.groups = std::move(s.groups);
  return out;
}

}  // namespace vessel
