#pragma once
// Command-line values of the suite's tools (glocal_plan, glocal_sim, glocal_generate): the whole
// text must be the number, or std::invalid_argument says "FLAG expects an integer, got 'TEXT'".
#include <string>

namespace glocal {

long long integerArg(const std::string& flag, const std::string& text);
double realArg(const std::string& flag, const std::string& text);

}  // namespace glocal
