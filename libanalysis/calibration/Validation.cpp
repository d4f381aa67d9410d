// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/Validation.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "libanalysis/drum/DrumComparison.h"
#include "libanalysis/drum/DrumOverlay.h"

namespace powdertwin::calibration {

std::vector<ConditionCheck> checkConditions(const std::vector<std::shared_ptr<const DrumCondition>>& conditions,
                                            const std::vector<bool>& fitted, const params::ParameterSet& set,
                                            int parallel, const std::atomic<bool>* cancel) {
  std::vector<ConditionCheck> out(conditions.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < conditions.size();) {
      const DrumCondition& c = *conditions[k];
      ConditionCheck& r = out[k];
      r.label = c.label();
      r.rpm = c.speed();
      r.fitted = k < fitted.size() ? fitted[k] : true;
      if (cancel && cancel->load()) {
        r.failed = true, r.error = "cancelled";
        continue;
      }
      try {
        const Simulated s = c.simulate(set, 1, cancel);
        r.wallSeconds = s.wallSeconds;
        if (!s.drum) {
          r.failed = true, r.error = "cancelled";
          continue;
        }
        const drum::DrumComparison cmp = drum::compareDrums(c.measurement(), *s.drum);
        const drum::ImageDifference d = c.imageDifference(s.residence);
        r.imageDifferenceMm2 = d.areaMm2;
        r.centroidShiftR = cmp.shiftR;
        r.centroidShiftMm = std::hypot(cmp.shiftR.x, cmp.shiftR.y) * c.conditions().radius * 1e3;
        r.angleDifferenceDeg = cmp.angleDifferenceDeg;
        if (s.detail.contains("drift")) r.warnings = s.detail["drift"].value("warnings", std::vector<std::string>{});
        r.overlay = drum::overlayBeds(d.experiment, d.simulation, c.measurement().drum);
      } catch (const std::exception& e) {
        r.failed = true;
        r.error = e.what();
      }
    }
  };
  const int workers = std::max(1, std::min(parallel > 0 ? parallel : static_cast<int>(std::thread::hardware_concurrency()),
                                           static_cast<int>(conditions.size())));
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return out;
}

nlohmann::json toJson(const ConditionCheck& c) {
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"label", c.label},
          {"rpm", c.rpm},
          {"fitted", c.fitted},
          {"failed", c.failed},
          {"error", c.error},
          {"image_difference_mm2", num(c.imageDifferenceMm2)},
          {"centroid_shift_r", {num(c.centroidShiftR.x), num(c.centroidShiftR.y)}},
          {"centroid_shift_mm", num(c.centroidShiftMm)},
          {"angle_difference_deg", num(c.angleDifferenceDeg)},
          {"wall_seconds", c.wallSeconds},
          {"warnings", c.warnings}};
}

}  // namespace powdertwin::calibration
