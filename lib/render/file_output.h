#pragma once
/// @file
/// Writing rendered bytes to a file, with the reason when it cannot be done.

#include <filesystem>
#include <string>
#include <string_view>

namespace zmpkit::render {

/// Writes `bytes` to `path`, replacing it. Empty on success, else why not ("No such file or
/// directory"); a file left half-written is removed.
std::string WriteFileBytes(const std::filesystem::path& path, std::string_view bytes);

}  // namespace zmpkit::render
