// SPDX-License-Identifier: Apache-2.0
#include "libanalysis/calibration/SimulationCache.h"

#include "libanalysis/params/ParameterSetJson.h"

namespace powdertwin::calibration {

std::string simulationKey(const params::ParameterSet& set, const Condition& condition) {
  const std::string variant = condition.variantKey();
  return params::toJson(set).dump() + "\n" + condition.label() + (variant.empty() ? "" : "\n" + variant);
}

bool SimulationCache::find(const std::string& key, Simulated& out) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(key);
  if (it == entries_.end()) return false;
  out = it->second;
  return true;
}

void SimulationCache::store(const std::string& key, const Simulated& s) {
  const std::lock_guard<std::mutex> lock(mutex_);
  entries_[key] = s;
}

std::size_t SimulationCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

}  // namespace powdertwin::calibration
