#include "zmpkit/core/assert.h"

#include <fmt/format.h>

namespace zmpkit::internal {

void FailDemand(const char* condition, const char* file, int line, const std::string& why) {
  throw InternalError(fmt::format("{}:{}: internal error: failed check '{}'{}{}", file, line,
                                  condition, why.empty() ? "" : ": ", why));
}

}  // namespace zmpkit::internal
