#pragma once
// Shortest decimal text that reads back to exactly the same double, so written YAML files are
// both readable (702.92, not 702.91999999999996) and lossless.
#include <string>

namespace glocal {

std::string shortestDouble(double value);

}  // namespace glocal
