#include "glocal_core/number_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace glocal {

std::string shortestDouble(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  // Plain decimals for the magnitudes of missions (metres, seconds); exponent form otherwise.
  const bool plain = value == 0.0 || (std::fabs(value) >= 1e-6 && std::fabs(value) < 1e15);
  for (int digits = plain ? 0 : 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, plain ? "%.*f" : "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  std::string text = buffer;
  // Keep a decimal point so the value reads back as a float in any YAML reader.
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

}  // namespace glocal
