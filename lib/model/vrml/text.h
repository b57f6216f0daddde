#pragma once
/// @file
/// Making untrusted bytes safe to quote in a diagnostic. Internal to the VRML loader.

#include <cstddef>
#include <string>
#include <string_view>

namespace zmpkit::vrml {

/// `text` with control and non-ASCII bytes written as \xNN, cut to `max_length` bytes (plus
/// "..." when cut), so that binary garbage cannot garble a terminal or a log.
std::string Printable(std::string_view text, std::size_t max_length);

/// A single byte quoted for a message: 'x' for printable ASCII, byte 0x00 otherwise.
std::string QuoteByte(unsigned char c);

}  // namespace zmpkit::vrml
