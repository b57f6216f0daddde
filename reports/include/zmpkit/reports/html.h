#pragma once
/// @file
/// HTML text from outside strings. Every trial name, file name, channel name and message that goes
/// into a report page goes through EscapeHtml, so a trial named `<script>` shows as text.

#include <string>
#include <string_view>

namespace zmpkit::reports {

/// `text` with & < > " ' replaced by their character references; safe inside element content and
/// inside a quoted attribute value.
std::string EscapeHtml(std::string_view text);

/// A folder name made from an outside name: letters, digits, '-' and '_' kept (at most 40), every
/// other byte dropped, then '-' and 8 hex digits of the name's hash, so two names never share a
/// folder by accident and no name can climb out of the report (`..`, `/`).
std::string SafeFileStem(std::string_view name);

}  // namespace zmpkit::reports
