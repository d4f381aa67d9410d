// SPDX-License-Identifier: Apache-2.0
// The JSON of a calibration's result (declared in Calibration.h): what `calibrate --json` prints.
#include <cmath>

#include "libanalysis/calibration/Calibration.h"
#include "libanalysis/params/ParameterSetJson.h"

namespace powdertwin::calibration {

using nlohmann::json;

json toJson(const CalibrationResult& r, const CalibrationProblem& p) {
  json j;
  j["parameters"] = params::toJson(r.parameters);
  j["simulations"] = r.simulations;
  j["resumed_trials"] = r.resumed;
  j["resumed_simulations"] = r.resumedSimulations;
  j["candidates"] = r.trials.size();
  j["wall_seconds"] = r.wallSeconds;
  j["objective"] = {{"value", r.objective}, {"parts", r.parts}, {"observations", r.observations},
                    {"start", r.startObjective}, {"from", r.objectiveFrom}};
  json unc = json::object();
  for (const auto& e : r.estimates)
    unc[e.name] = {{"value", e.value}, {"low", e.low}, {"high", e.high},
                   {"sd", std::isfinite(e.sd) ? json(e.sd) : json(nullptr)}, {"start", e.start}, {"at_bound", e.atBound}};
  j["uncertainty"] = unc;
  j["correlation"] = r.correlation;
  j["warnings"] = r.warnings;
  json trials = json::array();
  for (const auto& t : r.trials) {
    json x = json::object();
    for (std::size_t k = 0; k < p.free.size(); ++k) x[p.free[k].name] = t.x[k];
    trials.push_back({{"index", t.index}, {"parameters", x}, {"objective", t.failed ? json(nullptr) : json(t.objective)},
                      {"parts", t.parts}, {"wall_seconds", t.wallSeconds}, {"failed", t.failed}, {"error", t.error},
                      {"source", t.source}});
  }
  j["trials"] = trials;
  j["best_trial"] = r.bestTrial;
  j["cancelled"] = r.cancelled;
  json conditions = json::array();
  for (const auto& c : p.conditions) {
    json obs = json::array();
    for (const auto& o : c->observations()) obs.push_back({{"name", o.name}, {"measured", o.measured}, {"noise", o.noise}});
    conditions.push_back({{"label", c->label()}, {"kind", c->kind()}, {"observations", obs}});
  }
  j["conditions"] = conditions;
  return j;
}

}  // namespace powdertwin::calibration
