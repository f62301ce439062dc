#pragma once
// Parameters of the GA (paper section VI.B); defaults are the paper's. The one file that sets
// them is config/planner.yaml; this struct is what both the CLI and the planner node load it into.
#include <cstdint>
#include <string>

#include "glocal_core/run_config.h"

namespace glocal_planner {

struct GaParams {
  std::string mode = "paper";          // "paper": the paper's GA
  int population = 500;                // individuals
  int generations = 5000;              // generations (upper bound when time_limit_s is set)
  double mutation_probability = 0.10;  // chance an offspring is mutated, [0, 1]
  double elitism = 0.05;               // fraction of the population kept unchanged, [0, 1)
  int tournament_size = 2;             // selection of the non-elite parents, >= 1
  std::uint64_t seed = 1;              // RNG seed
  double time_limit_s = 0.0;           // wall-clock cap per plan [s]; 0 = no cap

  int eliteCount() const;
};

// The parameter table: every key of config/planner.yaml with the member it sets, walked by the
// YAML reader below and by the planner node's parameter-server reader, so each key is named once.
template <typename Visit>
void visitGaParams(GaParams& p, Visit&& visit) {
  visit("mode", p.mode);
  visit("population", p.population);
  visit("generations", p.generations);
  visit("mutation_probability", p.mutation_probability);
  visit("elitism", p.elitism);
  visit("tournament_size", p.tournament_size);
  visit("seed", p.seed);
  visit("time_limit_s", p.time_limit_s);
}

// Throws std::invalid_argument naming `source`, the parameter and its value.
void validate(const GaParams& params, const std::string& source);

// The planner's parameters against the run's: agents that predict the planner (approach adaptive,
// agent/replan_strategy lookahead) run its GA themselves, so it must not be time-limited (each
// agent's search would stop elsewhere). Throws std::invalid_argument naming both keys.
void validateForRun(const GaParams& params, const glocal::RunConfig& run);

// Loads every key of a planner YAML file (all keys required, unknown keys rejected) and validates.
// Throws std::invalid_argument naming the file, key and value.
GaParams loadGaParams(const std::string& path);
// The same, then the `planner:` section of an overlay file (any subset of the keys) on top.
GaParams loadGaParams(const std::string& path, const std::string& overlay);

}  // namespace glocal_planner
