#include "zmpkit/core/series.h"

#include <cmath>
#include <limits>
#include <numeric>

#include "zmpkit/core/assert.h"

namespace zmpkit {

Series::Series(std::vector<std::string> component_names, std::size_t samples)
    : component_names_(std::move(component_names)),
      values_(Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(component_names_.size()),
                                        static_cast<Eigen::Index>(samples),
                                        std::numeric_limits<double>::quiet_NaN())),
      valid_(component_names_.size() * samples, 0) {}

Series Series::FromValues(std::vector<std::string> component_names, Eigen::MatrixXd values) {
  ZMPKIT_DEMAND(static_cast<Eigen::Index>(component_names.size()) == values.rows());
  Series series;
  series.component_names_ = std::move(component_names);
  series.values_ = std::move(values);
  const std::size_t n = static_cast<std::size_t>(series.values_.size());
  series.valid_.resize(n);
  double* data = series.values_.data();  // column-major: sample-major like valid_
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = std::isfinite(data[i]);
    series.valid_[i] = finite ? 1 : 0;
    if (!finite) data[i] = std::numeric_limits<double>::quiet_NaN();
  }
  return series;
}

bool Series::sample_valid(std::size_t sample) const {
  const std::size_t n = components();
  for (std::size_t c = 0; c < n; ++c) {
    if (!valid_[sample * n + c]) return false;
  }
  return true;
}

void Series::Set(std::size_t component, std::size_t sample, double value) {
  ZMPKIT_DEMAND(component < components() && sample < size());
  if (std::isfinite(value)) {
    values_(static_cast<Eigen::Index>(component), static_cast<Eigen::Index>(sample)) = value;
    valid_[sample * components() + component] = 1;
  } else {
    Mask(component, sample);
  }
}

void Series::Mask(std::size_t component, std::size_t sample) {
  ZMPKIT_DEMAND(component < components() && sample < size());
  values_(static_cast<Eigen::Index>(component), static_cast<Eigen::Index>(sample)) =
      std::numeric_limits<double>::quiet_NaN();
  valid_[sample * components() + component] = 0;
}

std::size_t Series::masked_count() const {
  return valid_.size() - static_cast<std::size_t>(std::accumulate(valid_.begin(), valid_.end(), std::size_t{0}));
}

std::size_t TimeBase::FirstNonIncreasing() const {
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) return i;
  }
  return t.size();
}

}  // namespace zmpkit
