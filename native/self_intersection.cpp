#include "self_intersection.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <boost/function_output_iterator.hpp>

namespace vessel {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {
struct StopCollecting {};
}  // namespace

std::vector<std::pair<std::int64_t, std::int64_t>> self_intersecting_pairs(PointsView pts,
                                                                           TrianglesView tris,
                                                                           std::int64_t limit) {
  Mesh mesh = build_mesh(pts, tris);
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  auto collect = [&](const std::pair<Mesh::Face_index, Mesh::Face_index>& fp) {
    out.emplace_back(static_cast<std::int64_t>(fp.first.idx()),
                     static_cast<std::int64_t>(fp.second.idx()));
    if (limit > 0 && static_cast<std::int64_t>(out.size()) >= limit) throw StopCollecting{};
  };
  try {
    // Sequential on purpose: the parallel tag needs TBB and gives the same pairs.
    PMP::self_intersections(mesh, boost::make_function_output_iterator(collect));
  } catch (const StopCollecting&) {
  }
  return out;
}

}  // namespace vessel
