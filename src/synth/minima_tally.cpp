#include "modsynth/synth/minima_tally.hpp"

#include <algorithm>
#include <cmath>

namespace modsynth::synth {

void MinimaTally::add(double cost) {
  if (!std::isfinite(cost)) cost = 1e300;
  costs_.insert(std::upper_bound(costs_.begin(), costs_.end(), cost), cost);
}

// Sorted residuals in runs: a run goes on while a residual is within the tolerance of
// the run's first (smallest) one.
std::vector<int> MinimaTally::groupSizes() const {
  std::vector<int> sizes;
  double first = 0.0;
  for (std::size_t i = 0; i < costs_.size(); ++i) {
    if (i == 0 || costs_[i] > first + kRelativeTolerance * std::max(first, 1e-12)) {
      sizes.push_back(0);
      first = costs_[i];
    }
    ++sizes.back();
  }
  return sizes;
}

int MinimaTally::minima() const { return static_cast<int>(groupSizes().size()); }

int MinimaTally::seenOnce() const {
  const auto sizes = groupSizes();
  return static_cast<int>(std::count(sizes.begin(), sizes.end(), 1));
}

double MinimaTally::newMinimumChance() const {
  return costs_.empty() ? 1.0 : static_cast<double>(seenOnce()) / static_cast<double>(costs_.size());
}

}  // namespace modsynth::synth
