#include "core/planning/side_completion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace fitgrasp {

PointCloud CompleteOccludedSides(const PointCloud& cloud, const PlaneFit& plane,
                                 const SideCompletionOptions& options, bool floor_beyond_extent) {
  PointCloud out;
  out.frame_id = cloud.frame_id;
  if (!options.enabled || cloud.size() == 0 || !cloud.has_normals()) return out;
  // "Up": the plane normal turned toward the sensor.
  const Eigen::Vector3d sensor = cloud.sensor_origin.value_or(Eigen::Vector3d::Zero());
  Eigen::Vector3d up = plane.normal;
  double offset = plane.offset;
  if (up.dot(sensor) + offset < 0.0) {
    up = -up;
    offset = -offset;
  }
  const Eigen::Vector3d u =
      (std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY())
          .cross(up)
          .normalized();
  const Eigen::Vector3d v = up.cross(u);
  // Height map: highest point per cell (cells of points above the plane only).
  const double cell = options.cell;
  double u_min = std::numeric_limits<double>::infinity(), v_min = u_min, u_max = -u_min,
         v_max = -u_min;
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    u_min = std::min(u_min, p.dot(u));
    u_max = std::max(u_max, p.dot(u));
    v_min = std::min(v_min, p.dot(v));
    v_max = std::max(v_max, p.dot(v));
  }
  if (floor_beyond_extent) {
    // Room for the look-ahead past the outermost points: what lies there is floor.
    const double margin = (options.look_ahead_cells + 1) * cell;
    u_min -= margin;
    v_min -= margin;
    u_max += margin;
    v_max += margin;
  }
  const int nu = static_cast<int>((u_max - u_min) / cell) + 1;
  const int nv = static_cast<int>((v_max - v_min) / cell) + 1;
  if (static_cast<int64_t>(nu) * nv > 20'000'000) return out;  // Not a bin: leave it alone.
  std::vector<int> top(static_cast<size_t>(nu) * static_cast<size_t>(nv), -1);
  std::vector<float> height(top.size(), 0.0f);  // 0 = floor level or unseen.
  // The height-map cell of a point.
  auto cell_of = [&](const Eigen::Vector3d& p) {
    const int a = std::clamp(static_cast<int>((p.dot(u) - u_min) / cell), 0, nu - 1);
    const int b = std::clamp(static_cast<int>((p.dot(v) - v_min) / cell), 0, nv - 1);
    return static_cast<size_t>(b) * static_cast<size_t>(nu) + static_cast<size_t>(a);
  };
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    const double h = up.dot(p) + offset;
    if (h < options.min_step) continue;
    const size_t k = cell_of(p);
    if (top[k] < 0 || h > height[k]) {
      top[k] = i;
      height[k] = static_cast<float>(h);
    }
  }
  const double cos_tilt = std::cos(options.max_edge_tilt);
  const double cos_end_tilt = std::cos(std::max(options.max_edge_tilt, options.max_end_edge_tilt));
  const double cos_end_turn = std::cos(options.end_edge_min_turn);
  const int da[4] = {1, -1, 0, 0}, db[4] = {0, 0, 1, -1};
  // Pass 1: edge cells. A top-face cell is on an edge when, in one of the four grid directions,
  // the cell behind it is seen at about its height and the cell beyond is a cliff (empty or at
  // least min_step lower); the wall goes down to the highest level seen within the look-ahead
  // (the floor when none is seen). The grid directions only tell which way is out.
  struct Edge {
    Eigen::Vector2d out;  // Sum of the cliff directions.
    double low;           // The walls below the cell go down to this height above the plane.
    bool tilted;          // Its top point is tilted past max_edge_tilt: a tilted face's end.
  };
  std::vector<Edge> edges;
  std::vector<int> edge_of(top.size(), -1);
  for (int b = 0; b < nv; ++b) {
    for (int a = 0; a < nu; ++a) {
      const size_t k = static_cast<size_t>(b) * static_cast<size_t>(nu) + static_cast<size_t>(a);
      if (top[k] < 0) continue;
      const int i = top[k];
      // Not a top face (nor a tilted face's end, tested per point below): no sharp edge.
      if (cloud.normals.col(i).dot(up) < cos_end_tilt) continue;
      const double h = height[k];
      Eigen::Vector2d out_sum = Eigen::Vector2d::Zero();
      double low = h;
      for (int d = 0; d < 4; ++d) {
        // An edge has face behind it: the cell opposite the drop is seen at about this height
        // (ragged rows of cells along an edge would otherwise sprout sideways walls).
        const int ab = a - da[d], bb = b - db[d];
        if (ab < 0 || bb < 0 || ab >= nu || bb >= nv) continue;
        const size_t kb =
            static_cast<size_t>(bb) * static_cast<size_t>(nu) + static_cast<size_t>(ab);
        if (top[kb] < 0 || std::abs(height[kb] - h) > options.min_step) continue;
        double beyond = -1.0;
        bool inside = true;
        bool cliff = true;
        for (int s = 1; s <= options.look_ahead_cells && inside; ++s) {
          const int a2 = a + s * da[d], b2 = b + s * db[d];
          if (a2 < 0 || b2 < 0 || a2 >= nu || b2 >= nv) {
            inside = false;
            break;
          }
          const size_t k2 =
              static_cast<size_t>(b2) * static_cast<size_t>(nu) + static_cast<size_t>(a2);
          if (top[k2] < 0) continue;
          if (s == 1 && height[k2] > h - options.min_step) cliff = false;
          beyond = std::max(beyond, static_cast<double>(height[k2]));
        }
        if (!inside || !cliff) continue;
        const double level = std::max(0.0, beyond);
        if (h - level < options.min_step) continue;
        out_sum += Eigen::Vector2d(da[d], db[d]);
        low = std::min(low, level);
      }
      if (out_sum.squaredNorm() < 0.5) continue;  // No cliff, or two opposite ones cancel.
      edge_of[k] = static_cast<int>(edges.size());
      edges.push_back({out_sum.normalized(), low, cloud.normals.col(i).dot(up) < cos_tilt});
    }
  }
  // Face points per cell (CSR): the points of a cell within min_step of its top, the top face
  // there. Boundary points are found among them at the cloud's own resolution.
  std::vector<int> cell_start(top.size() + 1, 0), face;
  std::vector<size_t> cell_index(static_cast<size_t>(cloud.size()), top.size());
  for (int i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    const double h = up.dot(p) + offset;
    if (h < options.min_step) continue;
    const size_t k = cell_of(p);
    if (std::abs(h - height[k]) > options.min_step) continue;
    cell_index[static_cast<size_t>(i)] = k;
    ++cell_start[k + 1];
  }
  for (size_t k = 0; k < top.size(); ++k) cell_start[k + 1] += cell_start[k];
  face.resize(static_cast<size_t>(cell_start.back()));
  {
    std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
    for (int i = 0; i < cloud.size(); ++i) {
      const size_t k = cell_index[static_cast<size_t>(i)];
      if (k < top.size()) face[static_cast<size_t>(fill[k]++)] = i;
    }
  }
  auto uv = [&](int i) {
    const Eigen::Vector3d p = cloud.points.col(i);
    return Eigen::Vector2d(p.dot(u), p.dot(v));
  };
  // Calls f(k) for the cells within `reach` cells of cell (a, b).
  auto for_cells_near = [&](int a, int b, int reach, auto&& f) {
    for (int b2 = std::max(0, b - reach); b2 <= std::min(nv - 1, b + reach); ++b2) {
      for (int a2 = std::max(0, a - reach); a2 <= std::min(nu - 1, a + reach); ++a2) {
        f(static_cast<size_t>(b2) * static_cast<size_t>(nu) + static_cast<size_t>(a2));
      }
    }
  };
  // Boundary points: face points of edge cells whose face neighbours within boundary_radius
  // leave a gap of at least 90° toward the cliff (as PCL's BoundaryEstimation), outward along
  // the gap's bisector. One per grid cell would space a wall's columns 2 mm and its normal would
  // follow a few jittery points; a hex's walls came out with normals every 10°, not every 60°.
  struct Boundary {
    Eigen::Vector2d position, out;
    double high, low;
  };
  std::vector<Boundary> boundary;
  std::vector<int> boundary_start(top.size() + 1, 0);
  const int near_cells = std::max(1, static_cast<int>(std::ceil(options.boundary_radius / cell)));
  std::vector<double> angles;
  for (size_t k = 0; k < top.size(); ++k) {
    boundary_start[k] = static_cast<int>(boundary.size());
    if (edge_of[k] < 0) continue;
    const Edge& e = edges[static_cast<size_t>(edge_of[k])];
    const int a = static_cast<int>(k % static_cast<size_t>(nu));
    const int b = static_cast<int>(k / static_cast<size_t>(nu));
    for (int s2 = cell_start[k]; s2 < cell_start[k + 1]; ++s2) {
      const int i = face[static_cast<size_t>(s2)];
      const Eigen::Vector2d q = uv(i);
      const double hq = up.dot(cloud.points.col(i)) + offset;
      angles.clear();
      for_cells_near(a, b, near_cells, [&](size_t k2) {
        for (int s3 = cell_start[k2]; s3 < cell_start[k2 + 1]; ++s3) {
          const int j = face[static_cast<size_t>(s3)];
          if (j == i) continue;
          const Eigen::Vector2d d = uv(j) - q;
          const double hj = up.dot(cloud.points.col(j)) + offset;
          if (d.squaredNorm() > options.boundary_radius * options.boundary_radius ||
              std::abs(hj - hq) > options.min_step) {
            continue;
          }
          angles.push_back(std::atan2(d.y(), d.x()));
        }
      });
      if (angles.size() < 3) continue;  // Isolated: noise, not a face.
      std::sort(angles.begin(), angles.end());
      double gap = angles.front() + 2.0 * std::numbers::pi - angles.back();
      double middle = angles.back() + 0.5 * gap;
      for (size_t m = 1; m < angles.size(); ++m) {
        if (angles[m] - angles[m - 1] > gap) {
          gap = angles[m] - angles[m - 1];
          middle = angles[m - 1] + 0.5 * gap;
        }
      }
      if (gap < 0.5 * std::numbers::pi) continue;
      const Eigen::Vector2d outward(std::cos(middle), std::sin(middle));
      if (outward.dot(e.out) < 0.0) continue;  // A gap away from this cell's cliff.
      const Eigen::Vector3d n = cloud.normals.col(i);
      const double n_up = n.dot(up);
      if (e.tilted && n_up < cos_tilt) {
        // A tilted face: sharp only at its end, where the face runs across the cliff.
        if (n_up < cos_end_tilt) continue;
        const Eigen::Vector2d n_h(n.dot(u), n.dot(v));
        if (std::abs(n_h.normalized().dot(outward)) > cos_end_turn) continue;
      }
      boundary.push_back({q, outward, hq, e.low});
    }
  }
  boundary_start[top.size()] = static_cast<int>(boundary.size());
  // Pass 2: each boundary point's wall lies on the line fitted through the boundary points
  // around it facing about the same way (grid steps would make a slanted edge a staircase):
  // those within long_edge_fit_radius when they lie on a line within max_line_rms, else those
  // within edge_fit_radius under the same limit. It is moved out by edge_offset (the last point
  // seen on a top face lies inside its true edge), normal perpendicular to that line, toward the
  // cliff. A corner (no dominant direction) keeps the gap's direction.
  const double cos_same_side = std::cos(options.max_edge_turn);
  std::vector<Eigen::Vector3d> points, normals;
  std::vector<int32_t> labels;
  struct Line {
    Eigen::Vector2d normal, position;
  };
  // The line through the boundary points facing about the same way as `e` within `radius`,
  // if they lie on one within max_line_rms.
  std::vector<Eigen::Vector2d> near;  // Neighbours' positions relative to the edge point's.
  auto fit_line = [&](const Boundary& e, double radius) -> std::optional<Line> {
    const int reach = std::max(1, static_cast<int>(std::ceil(radius / cell)));
    const int a = std::clamp(static_cast<int>((e.position.x() - u_min) / cell), 0, nu - 1);
    const int b = std::clamp(static_cast<int>((e.position.y() - v_min) / cell), 0, nv - 1);
    near.clear();
    for_cells_near(a, b, reach, [&](size_t k2) {
      for (int j = boundary_start[k2]; j < boundary_start[k2 + 1]; ++j) {
        const Boundary& f = boundary[static_cast<size_t>(j)];
        if (f.out.dot(e.out) < cos_same_side) continue;  // Another side, or a thin part's back.
        const Eigen::Vector2d d = f.position - e.position;
        if (d.norm() <= radius) near.push_back(d);
      }
    });
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
    for (const Eigen::Vector2d& d : near) {
      sum += d;
      outer += d * d.transpose();
    }
    const int n = static_cast<int>(near.size());
    if (n < 3) return std::nullopt;
    const Eigen::Vector2d mean = sum / n;
    const Eigen::Matrix2d covariance = outer / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance);
    if (!(eig.eigenvalues()[1] > 4.0 * eig.eigenvalues()[0])) return std::nullopt;  // A corner.
    if (std::sqrt(std::max(0.0, eig.eigenvalues()[0])) > options.max_line_rms) return std::nullopt;
    Line line;
    line.normal = eig.eigenvectors().col(0);
    if (line.normal.dot(e.out) < 0.0) line.normal = -line.normal;
    // The edge point onto the fitted line (through the neighbours' mean).
    line.position = e.position + mean.dot(line.normal) * line.normal;
    return line;
  };
  std::vector<double> slopes;
  for (const Boundary& e : boundary) {
    // A long straight edge gets its direction from its whole length; a short or curved one
    // from the points next to it.
    std::optional<Line> line;
    if (options.longest_edge_fit_radius > options.long_edge_fit_radius) {
      line = fit_line(e, options.longest_edge_fit_radius);
    }
    if (!line) line = fit_line(e, options.long_edge_fit_radius);
    const bool long_line = line.has_value();
    if (!line) line = fit_line(e, options.edge_fit_radius);
    const Eigen::Vector2d normal = line ? line->normal : e.out;
    Eigen::Vector2d position = line ? line->position : e.position;
    position += options.edge_offset * normal;
    const Eigen::Vector3d out_h = normal.x() * u + normal.y() * v;
    const Eigen::Vector3d base = position.x() * u + position.y() * v - offset * up;
    // The wall stands square to the face it hangs from: below a face sloping down across a long
    // straight edge (a pitched part's end) it leans in. `lean` is its run inward per metre of
    // drop, and its normal turns to match. The median slope of the face's normals toward the
    // cliff between `near_m` and `far_m` behind the edge (within `far_m` of the boundary point),
    // when lean_min_points say it and min_lean_agreement of them lean its way; the normals right
    // at the edge blend in the drop and lean out.
    double lean = 0.0;
    const auto face_slope = [&](double near_m, double far_m) -> std::optional<double> {
      slopes.clear();
      const int reach = std::max(1, static_cast<int>(std::ceil(far_m / cell)));
      const int a = std::clamp(static_cast<int>((e.position.x() - u_min) / cell), 0, nu - 1);
      const int b = std::clamp(static_cast<int>((e.position.y() - v_min) / cell), 0, nv - 1);
      for_cells_near(a, b, reach, [&](size_t k2) {
        for (int s3 = cell_start[k2]; s3 < cell_start[k2 + 1]; ++s3) {
          const int j = face[static_cast<size_t>(s3)];
          const Eigen::Vector2d d = uv(j) - e.position;
          const double behind = -d.dot(normal);
          if (behind < near_m || d.norm() > far_m) continue;
          const Eigen::Vector3d n = cloud.normals.col(j);
          const double n_up = n.dot(up);
          if (std::abs(n_up) < 0.5) continue;  // Not the face: a side seen past it.
          slopes.push_back(n.dot(out_h) / n_up);
        }
      });
      if (slopes.size() < static_cast<size_t>(std::max(1, options.lean_min_points))) {
        return std::nullopt;
      }
      const auto mid = slopes.begin() + static_cast<std::ptrdiff_t>(slopes.size() / 2);
      std::nth_element(slopes.begin(), mid, slopes.end());
      const double median = *mid;
      const auto agree =
          std::count_if(slopes.begin(), slopes.end(), [&](double x) { return x * median > 0.0; });
      if (static_cast<double>(agree) <
          options.min_lean_agreement * static_cast<double>(slopes.size())) {
        return std::nullopt;
      }
      return median;
    };
    if (options.max_wall_lean > 0.0 && long_line) {
      const std::optional<double> near_slope =
          face_slope(options.lean_band_near, options.lean_band_far);
      const std::optional<double> far_slope =
          near_slope ? face_slope(options.lean_band_far, 2.0 * options.lean_band_far)
                     : std::nullopt;
      if (near_slope && far_slope &&
          std::abs(*near_slope - *far_slope) <= options.max_lean_change &&
          std::abs(std::atan(*near_slope)) >= options.min_wall_lean) {
        lean = std::tan(
            std::clamp(std::atan(*near_slope), -options.max_wall_lean, options.max_wall_lean));
      }
    }
    // A wall that does not lean keeps the edge's own normal, bit for bit.
    const Eigen::Vector3d out_dir = lean == 0.0 ? out_h : (out_h - lean * up).normalized();
    // Down to just above the lower level (a point on it belongs to that level), or max_depth.
    const double bottom =
        options.max_depth > 0.0 ? std::max(e.low, e.high - options.max_depth) : e.low;
    for (double z = e.high - options.spacing; z > bottom + 1e-6; z -= options.spacing) {
      points.push_back(base + z * up - (lean * (e.high - z)) * out_h);
      normals.push_back(out_dir);
      labels.push_back(kVirtualPointLabel);
    }
  }
  out.points.resize(3, static_cast<Eigen::Index>(points.size()));
  out.normals.resize(3, static_cast<Eigen::Index>(points.size()));
  for (size_t k = 0; k < points.size(); ++k) {
    out.points.col(static_cast<Eigen::Index>(k)) = points[k];
    out.normals.col(static_cast<Eigen::Index>(k)) = normals[k];
  }
  out.labels = std::move(labels);
  out.sensor_origin = cloud.sensor_origin;
  return out;
}

}  // namespace fitgrasp
