#include "glocal_planner/ga_params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace glocal_planner {

int GaParams::eliteCount() const {
  return std::max(1, static_cast<int>(std::lround(elitism * population)));
}

namespace {
template <typename T>
std::string show(const T& v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

[[noreturn]] void bad(const std::string& source, const std::string& key, const std::string& value,
                      const std::string& why) {
  throw std::invalid_argument(source + ": " + key + " = '" + value + "': " + why);
}
}  // namespace

void validate(const GaParams& p, const std::string& source) {
  if (p.mode != "paper" && p.mode != "enhanced") bad(source, "mode", p.mode, "must be 'paper' or 'enhanced'");
  if (p.population < 2) bad(source, "population", show(p.population), "must be >= 2");
  if (p.generations < 0) bad(source, "generations", show(p.generations), "must be >= 0");
  if (!(p.mutation_probability >= 0.0 && p.mutation_probability <= 1.0)) {
    bad(source, "mutation_probability", show(p.mutation_probability), "must be in [0, 1]");
  }
  if (!(p.elitism >= 0.0 && p.elitism < 1.0)) bad(source, "elitism", show(p.elitism), "must be in [0, 1)");
  if (p.tournament_size < 1 || p.tournament_size > p.population) {
    bad(source, "tournament_size", show(p.tournament_size), "must be in [1, population]");
  }
  if (!std::isfinite(p.time_limit_s) || p.time_limit_s < 0.0) {
    bad(source, "time_limit_s", show(p.time_limit_s), "must be >= 0 seconds (0 = no limit)");
  }
}

void validateForRun(const GaParams& p, const glocal::RunConfig& run) {
  if (run.predictsThePlanner() && p.time_limit_s > 0) {
    std::ostringstream v;
    v << p.time_limit_s;
    throw std::invalid_argument("planner/time_limit_s = '" + v.str() +
                                "': must be 0 with agent/replan_strategy lookahead (the agents run the planner's GA "
                                "to predict it; a time-limited search stops elsewhere on each)");
  }
}

namespace {
YAML::Node loadFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    bad(path, "(file)", path, "cannot open planner parameter file");
  } catch (const YAML::ParserException& e) {
    bad(path, "(syntax)", "line " + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg);
  }
}

// Reads the keys of `map` into `p`. With `required` every key must be there (the defaults file);
// an overlay may set any subset. Unknown keys and wrong types are errors either way.
void apply(const YAML::Node& map, const std::string& source, bool required, GaParams& p) {
  if (!map.IsMap()) bad(source, "(document)", "", "must be a mapping of parameter: value");
  std::set<std::string> keys;
  visitGaParams(p, [&](const char* key, auto&) { keys.insert(key); });
  for (const auto& kv : map) {
    // `? [a, b]: 1` makes a key that is not a name (found by glocal_fuzz).
    if (!kv.first.IsScalar()) bad(source, "(key)", "", "a key must be a plain name");
    const std::string key = kv.first.Scalar();
    if (!keys.count(key)) bad(source, key, kv.second.IsScalar() ? kv.second.Scalar() : "", "unknown parameter");
  }
  auto get = [&](const char* key, auto& into) {
    const YAML::Node node = map[key];
    if (!node.IsDefined() || node.IsNull()) {
      if (required) bad(source, key, "", "required parameter is missing");
      return;
    }
    try {
      into = node.as<std::decay_t<decltype(into)>>();
    } catch (const YAML::Exception&) {
      bad(source, key, node.IsScalar() ? node.Scalar() : "", "has the wrong type");
    }
  };
  visitGaParams(p, get);
}
}  // namespace

GaParams loadGaParams(const std::string& path) {
  GaParams p;
  apply(loadFile(path), path, /*required=*/true, p);
  validate(p, path);
  return p;
}

GaParams loadGaParams(const std::string& path, const std::string& overlay) {
  GaParams p = loadGaParams(path);
  if (overlay.empty()) return p;
  const YAML::Node section = loadFile(overlay)["planner"];
  if (!section.IsDefined() || section.IsNull()) return p;
  const std::string source = overlay + " (planner)";
  apply(section, source, /*required=*/false, p);
  validate(p, source);
  return p;
}

}  // namespace glocal_planner
