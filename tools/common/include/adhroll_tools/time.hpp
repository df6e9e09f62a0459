// The current time, as the tools print and store it (internal to adhroll's programs; not installed).
#pragma once
#include <string>

namespace adhroll::tools {

/// The current UTC time in ISO 8601, e.g. "2026-12-14T05:59:20Z" (the tables' `created` attribute, the
/// report's header).
std::string utc_now();

}  // namespace adhroll::tools
