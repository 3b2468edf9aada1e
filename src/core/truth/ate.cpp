#include "core/truth/ate.h"

#include <cmath>

#include "core/check.h"

namespace scout {

double AteAccumulator::rms() const {
  return steps_ == 0 ? 0.0 : std::sqrt(sum_squares_ / static_cast<double>(steps_));
}

double rms_distance(std::span<const Vec2> beliefs, std::span<const Vec2> truths) {
  SCOUT_CHECK(beliefs.size() == truths.size());
  AteAccumulator ate;
  for (std::size_t k = 0; k < beliefs.size(); ++k) ate.add(beliefs[k], truths[k]);
  return ate.rms();
}

}  // namespace scout
