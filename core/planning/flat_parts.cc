#include "core/planning/flat_parts.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/nearest_neighbor_index.h"

namespace fitgrasp {
namespace {

// Below the plane by this much still counts as on it (noise), metres.
constexpr double kBelowTolerance = 0.005;
// Every neighbourhood here is used as a set (a median, a mean, a count, a flood fill): nanoflann
// need not sort it.
constexpr bool kUnsorted = false;

double Median(std::vector<double>* v) {
  const auto mid = v->begin() + static_cast<long>(v->size() / 2);
  std::nth_element(v->begin(), mid, v->end());
  return *mid;
}

}  // namespace

FlatParts FindFlatParts(PointCloud* cloud, const PlaneFit& plane,
                        const std::function<bool(int)>& inside, const FlatPartOptions& options) {
  FlatParts out;
  out.role.assign(static_cast<size_t>(cloud->size()), FlatPartRole::kOther);
  if (!(options.min_height > 0.0)) return out;
  const Eigen::Vector3d n = plane.normal;
  std::vector<int> low;   // Candidates, cloud indices.
  std::vector<int> high;  // Higher points inside, cloud indices.
  std::vector<double> height(static_cast<size_t>(cloud->size()), 0.0);
  for (int i = 0; i < cloud->size(); ++i) {
    if (!inside(i)) continue;
    const double h = n.dot(cloud->points.col(i)) + plane.offset;
    height[static_cast<size_t>(i)] = h;
    if (h > options.max_height) {
      high.push_back(i);
    } else if (h > -kBelowTolerance) {
      low.push_back(i);
    }
  }
  if (low.empty()) return out;
  auto projected = [&](const std::vector<int>& ids) {
    Eigen::Matrix3Xd q(3, static_cast<long>(ids.size()));
    for (size_t k = 0; k < ids.size(); ++k) {
      const int i = ids[k];
      q.col(static_cast<long>(k)) = cloud->points.col(i) - height[static_cast<size_t>(i)] * n;
    }
    return q;
  };
  const Eigen::Matrix3Xd q_low = projected(low);
  const NearestNeighborIndex low_index(q_low);
  const NearestNeighborIndex high_index(projected(high));

  // Each candidate's neighbourhood median against min_height: the median (Median's element
  // n / 2 of n) reaches it when at most n / 2 of the heights lie below it.
  std::vector<char> up(low.size(), 0);
  for (size_t k = 0; k < low.size(); ++k) {
    const std::vector<Neighbor> near =
        low_index.WithinRadius(q_low.col(static_cast<long>(k)), options.radius, kUnsorted);
    size_t below = 0;
    for (const Neighbor& m : near) {
      below += height[static_cast<size_t>(low[static_cast<size_t>(m.index)])] < options.min_height;
    }
    up[k] = below <= near.size() / 2 ? 1 : 0;
  }

  // The floor's depth noise (robust σ of the candidates below min_height).
  std::vector<double> h;
  for (size_t k = 0; k < low.size(); ++k) {
    if (!up[k]) h.push_back(height[static_cast<size_t>(low[k])]);
  }
  double noise = 0.0;
  if (!h.empty()) {
    const double mid = Median(&h);
    for (double& v : h) v = std::abs(v - mid);
    noise = 1.4826 * Median(&h);
  }

  // Parts: candidates above min_height linked within the radius.
  std::vector<int> part_of(low.size(), -1);
  std::vector<int> members;
  std::vector<int> stack;
  std::vector<char> refined(low.size(), 0);
  for (size_t seed = 0; seed < low.size(); ++seed) {
    if (!up[seed] || part_of[seed] >= 0) continue;
    const int id = static_cast<int>(seed);
    members.clear();
    stack.assign(1, id);
    part_of[seed] = id;
    int beside_high = 0;  // Members with a higher point within the radius.
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      members.push_back(k);
      const Eigen::Vector3d q = q_low.col(k);
      if (high_index.size() > 0 &&
          high_index.Nearest(q).distance_squared <= options.radius * options.radius) {
        ++beside_high;
      }
      for (const Neighbor& m : low_index.WithinRadius(q, options.radius, kUnsorted)) {
        if (up[static_cast<size_t>(m.index)] && part_of[static_cast<size_t>(m.index)] < 0) {
          part_of[static_cast<size_t>(m.index)] = id;
          stack.push_back(m.index);
        }
      }
    }
    // A base hugs its part all round; a flat part's own noise reaches past max_height only
    // here and there.
    if (static_cast<int>(members.size()) < options.min_points) {  // The floor's noise.
      for (int k : members) up[static_cast<size_t>(k)] = 0;
      continue;
    }
    if (beside_high > options.max_beside_higher * static_cast<double>(members.size())) continue;
    h.clear();
    for (int k : members) h.push_back(height[static_cast<size_t>(low[static_cast<size_t>(k)])]);
    const double top = Median(&h);
    // The part's edge, again: on the first radius a point in a bore up to 1.25 mm from its
    // edge still has a median above min_height (most of its neighbours are the ring's). Over
    // edge_radius the mean height (the better estimate in Gaussian noise: on a synthetic 2 mm
    // washer sampled every 1.5 mm the median over 1.5 mm put points up to 1.7 mm into its bore,
    // the mean over 2 mm 1.0 mm) against half the part's top decides, and the point itself must
    // stand no more than a noise σ below that half.
    std::vector<int> near;
    for (int k : members) {
      for (const Neighbor& m : low_index.WithinRadius(q_low.col(k), options.radius, kUnsorted)) {
        if (!refined[static_cast<size_t>(m.index)]) {
          refined[static_cast<size_t>(m.index)] = 1;
          part_of[static_cast<size_t>(m.index)] = id;  // Not the seed of another part.
          near.push_back(m.index);
        }
      }
    }
    for (int k : near) {
      h.clear();
      for (const Neighbor& m :
           low_index.WithinRadius(q_low.col(k), options.edge_radius, kUnsorted)) {
        h.push_back(height[static_cast<size_t>(low[static_cast<size_t>(m.index)])]);
      }
      double mean = 0.0;
      for (double v : h) mean += v;
      mean /= static_cast<double>(h.size());
      const double own = height[static_cast<size_t>(low[static_cast<size_t>(k)])];
      up[static_cast<size_t>(k)] = mean >= 0.5 * top && own >= 0.5 * top - noise ? 1 : 0;
    }
    // A point so drawn with fewer than edge_support of its neighbours (over the first radius)
    // drawn too is noise in the floor beside the part (one 1.6 mm into a 10.5 mm bore shrank
    // its rim by 0.8 mm).
    members.clear();
    std::vector<char> kept(near.size(), 0);
    for (size_t j = 0; j < near.size(); ++j) {
      const int k = near[j];
      if (!up[static_cast<size_t>(k)]) continue;
      int others = 0;
      int drawn = 0;
      for (const Neighbor& m : low_index.WithinRadius(q_low.col(k), options.radius, kUnsorted)) {
        if (m.index == k) continue;
        ++others;
        drawn += up[static_cast<size_t>(m.index)];
      }
      if (drawn > 0 && drawn >= options.edge_support * others) {
        kept[j] = 1;
        members.push_back(k);
      }
    }
    for (size_t j = 0; j < near.size(); ++j) up[static_cast<size_t>(near[j])] = kept[j];
    for (int k : members) {
      const int i = low[static_cast<size_t>(k)];
      cloud->points.col(i) -= (height[static_cast<size_t>(i)] - top) * n;
      if (cloud->has_normals()) cloud->normals.col(i) = n;
      out.role[static_cast<size_t>(i)] = FlatPartRole::kFlatPart;
    }
    ++out.parts;
    out.part_points += static_cast<int>(members.size());
  }
  for (size_t k = 0; k < low.size(); ++k) {
    if (!up[k]) {
      out.role[static_cast<size_t>(low[k])] = FlatPartRole::kFloor;
      ++out.floor_points;
    }
  }
  return out;
}

}  // namespace fitgrasp
