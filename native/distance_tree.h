// The AABB tree behind DistanceTree, shared by distance.cpp (queries) and
// band.cpp (the narrow-band refinement); not part of the binding layer's API.
#pragma once

#include "distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace vessel {

using Triangle = K::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

// CGAL's closest-point search (AABB_tree::closest_point / closest_point_and_primitive:
// the same Projection_traits steps in the same traversal), with one shortcut that
// changes no result: a triangle that a cheap double-precision lower bound of its
// distance already puts beyond the current closest point, with a safety margin far
// above the rounding of either side, is skipped instead of projected (CGAL would
// project it, find it farther and keep the current point). On dense meshes most of a
// query's visited triangles are such: their boxes reach into the search sphere, the
// triangles do not.
class ClosestTraits {
 public:
  using Node = CGAL::AABB_node<Tree::AABB_traits>;
  ClosestTraits(const Point& q, const Point& hint, TriangleIt hint_id, const Tree::AABB_traits& traits)
      : closest_(hint), id_(hint_id), traits_(traits) {
    scale_ = 1.0 + std::max({std::abs(q.x()), std::abs(q.y()), std::abs(q.z())});
    update_threshold(q);
  }
  constexpr bool go_further() const { return true; }
  void intersection(const Point& q, const Primitive& primitive) {
    const Triangle& t = *primitive.id();
    if (surely_farther(q, t)) return;
    // As CGAL's AABB_traits::Closest_point and Projection_traits::intersection.
    const K k;
    Point c = k.construct_projected_point_3_object()(t, q);
    if (k.compare_distance_3_object()(q, c, closest_) == CGAL::LARGER) c = closest_;
    if (!k.equal_3_object()(c, closest_)) {
      id_ = primitive.id();
      closest_ = c;
      update_threshold(q);
    }
  }
  // CGAL's test: the closed ball about q through closest_ (its squared radius as CGAL
  // computes it, in double) meets the box, by an exact predicate. Decided here in double
  // where the box's squared distance is clearly on one side (its rounding is a few ulps);
  // the predicate itself only for the rest.
  bool do_intersect(const Point& q, const Node& node) const {
    const CGAL::Bbox_3& bb = node.bbox();
    double d = 0.0;
    auto axis = [&d](double c, double lo, double hi) {
      if (c < lo) d += (lo - c) * (lo - c);
      else if (c > hi) d += (c - hi) * (c - hi);
    };
    axis(q.x(), bb.xmin(), bb.xmax());
    axis(q.y(), bb.ymin(), bb.ymax());
    axis(q.z(), bb.zmin(), bb.zmax());
    if (d < radius2_ * (1.0 - 1e-12)) return true;
    if (d > radius2_ * (1.0 + 1e-12)) return false;
    return traits_.compare_distance_object()(q, bb, closest_) == CGAL::SMALLER;
  }
  const Point& closest() const { return closest_; }
  TriangleIt closest_id() const { return id_; }

 private:
  // Squared distance beyond which a triangle is surely farther than closest_: its true
  // distance exceeds closest_'s by more than the rounding of the bound below and of
  // CGAL's projected point (a few ulps of the coordinates).
  void update_threshold(const Point& q) {
    radius2_ = K().compute_squared_distance_3_object()(q, closest_);
    const double b = std::sqrt(radius2_);
    const double r = b + 1e-11 * (scale_ + b);
    threshold_ = r * r * (1.0 + 1e-9);
  }
  // dist(q, t)^2 >= dist(q, plane)^2 + (in-plane distance of q's projection to each
  // edge's half-plane)^2; skipped for needle-like triangles, where the normal is inexact.
  bool surely_farther(const Point& q, const Triangle& t) const {
    const Point &a = t.vertex(0), &b = t.vertex(1), &c = t.vertex(2);
    const double ab[3] = {b.x() - a.x(), b.y() - a.y(), b.z() - a.z()};
    const double ac[3] = {c.x() - a.x(), c.y() - a.y(), c.z() - a.z()};
    const double bc[3] = {c.x() - b.x(), c.y() - b.y(), c.z() - b.z()};
    const double n[3] = {ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]};
    const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const double lab = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    const double lac = ac[0] * ac[0] + ac[1] * ac[1] + ac[2] * ac[2];
    if (!(nn > 1e-8 * lab * lac)) return false;
    const double ap[3] = {q.x() - a.x(), q.y() - a.y(), q.z() - a.z()};
    const double s = n[0] * ap[0] + n[1] * ap[1] + n[2] * ap[2];
    const double plane = s * s / nn;
    if (plane > threshold_) return true;
    // Outward in-plane normal of edge e (e x n) dotted with q minus a point of e.
    auto outside = [&](const double* e, double px, double py, double pz, double ee) {
      const double m[3] = {e[1] * n[2] - e[2] * n[1], e[2] * n[0] - e[0] * n[2], e[0] * n[1] - e[1] * n[0]};
      const double u = m[0] * px + m[1] * py + m[2] * pz;
      return u > 0.0 ? u * u / (ee * nn) : 0.0;
    };
    const double lbc = bc[0] * bc[0] + bc[1] * bc[1] + bc[2] * bc[2];
    const double ca[3] = {-ac[0], -ac[1], -ac[2]};
    const double e2 = std::max({outside(ab, ap[0], ap[1], ap[2], lab),
                                outside(bc, q.x() - b.x(), q.y() - b.y(), q.z() - b.z(), lbc),
                                outside(ca, q.x() - c.x(), q.y() - c.y(), q.z() - c.z(), lac)});
    return plane + e2 > threshold_;
  }

  Point closest_;
  TriangleIt id_;
  const Tree::AABB_traits& traits_;
  double scale_ = 1.0, threshold_ = 0.0, radius2_ = 0.0;
};

// tree.closest_point_and_primitive(q, {hint, hint_id}) with ClosestTraits.
inline std::pair<Point, TriangleIt> closest_point_and_primitive(const Tree& tree, const Point& q, const Point& hint,
                                                                TriangleIt hint_id) {
  ClosestTraits traits(q, hint, hint_id, tree.traits());
  tree.traversal(q, traits);
  return {traits.closest(), traits.closest_id()};
}

// tree.closest_point(q, hint): CGAL starts from the first primitive's id.
inline Point closest_point(const Tree& tree, const Point& q, const Point& hint, TriangleIt first) {
  return closest_point_and_primitive(tree, q, hint, first).first;
}

struct DistanceTree::Impl {
  std::vector<Triangle> soup;
  // The mesh's vertex indices of each soup triangle (degenerate ones are left out).
  std::vector<std::array<std::int64_t, 3>> corners;
  std::int64_t n_vertices = 0;
  Tree tree;
};

}  // namespace vessel
