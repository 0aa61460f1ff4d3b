#include "core/collision/sweep_schedule.h"

#include <algorithm>
#include <cmath>

namespace fitgrasp {

SweepSchedule MakeSweepSchedule(double approach_distance, double step, double open_width,
                                double width, double release_sign) {
  SweepSchedule schedule;
  if (!(step > 0.0) || !std::isfinite(step)) return schedule;
  if (approach_distance > 0.0 && std::isfinite(approach_distance)) {
    const int steps = static_cast<int>(std::ceil(approach_distance / step));
    schedule.approach_offsets.reserve(static_cast<size_t>(steps));
    for (int k = 1; k <= steps; ++k) {
      schedule.approach_offsets.push_back(std::min(approach_distance, k * step));
    }
  }
  const double sign = release_sign < 0.0 ? -1.0 : 1.0;
  const double travel = sign * (open_width - width);
  if (travel > 0.0 && std::isfinite(travel)) {
    const int steps = static_cast<int>(std::ceil(travel / (2.0 * step)));
    schedule.closing_widths.reserve(static_cast<size_t>(steps));
    for (int k = 0; k < steps; ++k)
      schedule.closing_widths.push_back(open_width - sign * 2.0 * step * k);
  }
  return schedule;
}

}  // namespace fitgrasp
