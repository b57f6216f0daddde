#pragma once
/// @file
/// Checks of zmpkit's own invariants. A failed check is a bug in zmpkit, not bad input: bad input
/// goes to a DiagnosticSink (diagnostics.h). A failed check throws zmpkit::InternalError carrying
/// the condition, file and line, so the CLI can report it and exit with its documented code.

#include <stdexcept>
#include <string>

namespace zmpkit {

/// Thrown when one of zmpkit's own invariants does not hold (a bug, never bad input).
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {
[[noreturn]] void FailDemand(const char* condition, const char* file, int line, const std::string& why);
}  // namespace internal

}  // namespace zmpkit

/// Checks an invariant in every build type.
#define ZMPKIT_DEMAND(condition)                                                   \
  do {                                                                              \
    if (!(condition)) ::zmpkit::internal::FailDemand(#condition, __FILE__, __LINE__, {}); \
  } while (false)

/// Checks an invariant, with an explanation for the reader of the failure.
#define ZMPKIT_DEMAND_MSG(condition, why)                                          \
  do {                                                                              \
    if (!(condition)) ::zmpkit::internal::FailDemand(#condition, __FILE__, __LINE__, (why)); \
  } while (false)
