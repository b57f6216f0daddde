#include "io/manifest_keys.h"

#include <algorithm>
#include <vector>

namespace zmpkit::io {

std::size_t EditDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  }
  return at(n, m);
}

std::string NearestKey(std::string_view key, std::span<const std::string_view> valid) {
  std::string_view best;
  std::size_t best_distance = 3;
  for (std::string_view candidate : valid) {
    const std::size_t distance = EditDistance(key, candidate);
    if (distance < best_distance) best = candidate, best_distance = distance;
  }
  if (best.empty() || 2 * best_distance >= key.size()) return {};
  return std::string(best);
}

}  // namespace zmpkit::io
