#include "glocal_planner/mission_planner.h"

#include "glocal_planner/genetic_planner.h"

namespace glocal_planner {

GaParams runGaParams(GaParams configured, std::uint64_t run_seed) {
  configured.seed = planSeed(configured.seed, run_seed);
  return configured;
}

glocal::Plan planMission(const glocal::Mission& mission, const glocal::PlanningProblem& problem, const GaParams& run_ga,
                         std::uint64_t plan_id) {
  GaParams params = run_ga;
  params.seed = planSeed(run_ga.seed, plan_id);
  const PlanResult r = GeneticPlanner(params).plan(problem);
  return glocal::planFromRoutes(mission, problem, r.routes,
                                glocal::PlannerInfo{params.population, r.generations, params.seed, r.wall_time_s, params.mode});
}

}  // namespace glocal_planner
