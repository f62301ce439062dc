#include "glocal_core/cli_args.h"

#include <stdexcept>

namespace glocal {

namespace {
template <typename Parse>
auto whole(const std::string& flag, const std::string& text, const char* what, Parse parse) {
  std::size_t used = 0;
  decltype(parse(text, &used)) v{};
  try {
    v = parse(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw std::invalid_argument(flag + " expects " + what + ", got '" + text + "'");
  return v;
}
}  // namespace

long long integerArg(const std::string& flag, const std::string& text) {
  return whole(flag, text, "an integer", [](const std::string& t, std::size_t* used) { return std::stoll(t, used); });
}

double realArg(const std::string& flag, const std::string& text) {
  return whole(flag, text, "a number", [](const std::string& t, std::size_t* used) { return std::stod(t, used); });
}

}  // namespace glocal
