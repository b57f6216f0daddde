#pragma once
// Variants of the committed sample trial walk4-stabilized made inside a test (no copies of data in
// the tree): its manifest without some channels, or its CSV cut short.

#include <filesystem>
#include <string>
#include <vector>

namespace zmpkit::testing {

/// walk4-stabilized's manifest written to `dir`, reading `csv` (absolute), its robot by absolute
/// path, without the channels whose role is in `drop_roles`. Returns the manifest's path.
std::string DeriveWalkTrial(const std::string& dir, const std::filesystem::path& csv,
                            const std::vector<std::string>& drop_roles);

/// walk4-stabilized's CSV cut to its header and the first `samples` rows, written to `dir`.
std::filesystem::path CutWalkCsv(const std::string& dir, std::size_t samples);

/// The whole file as bytes (empty when it cannot be read).
std::string ReadWholeFile(const std::filesystem::path& path);
/// `text` split at newlines (a last line without one included).
std::vector<std::string> SplitLines(const std::string& text);

/// walk4-stabilized's folder.
std::filesystem::path WalkTrial();

}  // namespace zmpkit::testing
