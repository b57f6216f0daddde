#pragma once
/// @file
/// Shards of a batch for running it on many machines (a Slurm job array): shard i of N takes the
/// trials at positions i, i + N, i + 2N, ... of the batch's list. The list's order is the batch
/// file's (or the command line's), so every shard of one batch agrees on the partition.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace zmpkit::reports {

struct ShardSpec {
  std::size_t index{0};  ///< 0-based
  std::size_t count{1};
};

/// "i/N" with 0 <= i < N; nullopt with `error` set otherwise.
std::optional<ShardSpec> ParseShard(std::string_view text, std::string& error);

/// The positions of `trials` trials that `shard` takes, ascending.
std::vector<std::size_t> ShardPositions(std::size_t trials, const ShardSpec& shard);

}  // namespace zmpkit::reports
