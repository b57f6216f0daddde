#include "zmpkit/reports/shard.h"

#include <charconv>

namespace zmpkit::reports {
namespace {

bool ParseCount(std::string_view text, std::size_t& value) {
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::optional<ShardSpec> ParseShard(std::string_view text, std::string& error) {
  const std::size_t slash = text.find('/');
  ShardSpec shard;
  if (slash == std::string_view::npos || !ParseCount(text.substr(0, slash), shard.index) ||
      !ParseCount(text.substr(slash + 1), shard.count)) {
    error = "--shard: '" + std::string(text) + "' is not i/N (two whole numbers, e.g. 0/4)";
    return std::nullopt;
  }
  if (shard.count == 0 || shard.index >= shard.count) {
    error = "--shard: '" + std::string(text) + "': need N >= 1 and 0 <= i < N (shards count from 0)";
    return std::nullopt;
  }
  return shard;
}

std::vector<std::size_t> ShardPositions(std::size_t trials, const ShardSpec& shard) {
  std::vector<std::size_t> positions;
  for (std::size_t k = shard.index; k < trials; k += shard.count) positions.push_back(k);
  return positions;
}

}  // namespace zmpkit::reports
