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

glocal::Plan initialPlan(const glocal::Mission& mission, glocal::Approach approach, const GaParams& run_ga) {
  if (approach != glocal::Approach::Agents) return planMission(mission, glocal::initialProblem(mission), run_ga, 0);
  glocal::Plan empty;
  empty.mission = mission.name;
  empty.assignments.assign(mission.agents.size(), {});
  empty.planner = glocal::PlannerInfo{0, 0, run_ga.seed, 0.0, "none (approach agents)"};
  return empty;
}

}  // namespace glocal_planner
