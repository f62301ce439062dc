#include "glocal_core/plan.h"

#include "glocal_core/atomic_file.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "glocal_core/mission_error.h"
#include "glocal_core/number_format.h"

namespace glocal {

Plan planFromRoutes(const Mission& mission, const PlanningProblem& problem, const std::vector<Route>& routes,
                    const PlannerInfo& info) {
  Plan plan;
  plan.mission = mission.name;
  plan.planner = info;
  plan.assignments.assign(mission.agents.size(), {});
  for (std::size_t a = 0; a < problem.agents.size(); ++a) {
    const PlanningAgent& pa = problem.agents[a];
    auto& tasks = plan.assignments[pa.mission_index];
    if (pa.fixed_task >= 0) tasks.push_back(pa.fixed_task);
    for (int t : routes.at(a)) tasks.push_back(problem.tasks[t].mission_index);
  }
  TravelTable table(problem);
  const RouteScore score = glocal::score(problem, table, routes);
  plan.makespan_s = score.makespan_s;
  plan.objective = score.objective;
  return plan;
}

double planMakespan(const Mission& mission, const Plan& plan) {
  const PlanningProblem problem = initialProblem(mission);
  // Planning-task index of mission task t is t for the initial problem (nothing done yet).
  std::vector<Route> routes(plan.assignments.begin(), plan.assignments.end());
  TravelTable table(problem);
  return makespan(problem, table, routes);
}

std::string planToYaml(const Mission& mission, const Plan& plan) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "mission" << YAML::Value << plan.mission;
  out << YAML::Key << "makespan" << YAML::Value << shortestDouble(plan.makespan_s);
  if (!mission.objective.isDefault()) out << YAML::Key << "objective" << YAML::Value << shortestDouble(plan.objective);
  out << YAML::Key << "planner" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "population" << YAML::Value << plan.planner.population;
  out << YAML::Key << "generations" << YAML::Value << plan.planner.generations;
  out << YAML::Key << "seed" << YAML::Value << plan.planner.seed;
  out << YAML::Key << "wall_time_s" << YAML::Value << shortestDouble(plan.planner.wall_time_s);
  out << YAML::Key << "mode" << YAML::Value << plan.planner.mode;
  out << YAML::EndMap;
  out << YAML::Key << "assignments" << YAML::Value << YAML::BeginMap;
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    std::vector<std::string> names;
    for (int t : plan.assignments.at(a)) names.push_back(mission.tasks[t].name);
    out << YAML::Key << mission.agents[a].name << YAML::Value << YAML::Flow << names;
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void savePlan(const Mission& mission, const Plan& plan, const std::string& path) {
  try {
    writeFileAtomically(path, planToYaml(mission, plan));
  } catch (const std::runtime_error& e) {
    throw MissionError(path, "(file)", path, std::string("cannot write plan file: ") + e.what());
  }
}

Plan loadPlan(const Mission& mission, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw MissionError(path, "(file)", path, "cannot open plan file");
  } catch (const YAML::ParserException& e) {
    throw MissionError(path, "(syntax)", "line " + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg);
  }
  try {
    Plan plan;
    plan.mission = root["mission"].as<std::string>();
    if (plan.mission != mission.name) {
      throw MissionError(path, "mission", plan.mission, "plan is for another mission than '" + mission.name + "'");
    }
    plan.makespan_s = root["makespan"].as<double>();
    plan.objective = root["objective"] ? root["objective"].as<double>() : plan.makespan_s;
    if (const YAML::Node p = root["planner"]) {
      plan.planner.population = p["population"].as<int>(0);
      plan.planner.generations = p["generations"].as<int>(0);
      plan.planner.seed = p["seed"].as<std::uint64_t>(0);
      plan.planner.wall_time_s = p["wall_time_s"].as<double>(0.0);
      plan.planner.mode = p["mode"].as<std::string>("paper");
    }
    plan.assignments.assign(mission.agents.size(), {});
    std::vector<int> seen(mission.tasks.size(), 0);
    const YAML::Node assignments = root["assignments"];
    if (!assignments.IsMap()) throw MissionError(path, "assignments", "", "must be a mapping agent -> [tasks]");
    for (const auto& kv : assignments) {
      if (!kv.first.IsScalar()) throw MissionError(path, "assignments", "", "agent names must be plain names");
      const std::string agent = kv.first.Scalar();
      const int a = mission.agentIndex(agent);
      if (a < 0) throw MissionError(path, "assignments." + agent, agent, "unknown agent");
      for (const auto& task_node : kv.second) {
        const std::string task = task_node.as<std::string>();
        const int t = mission.taskIndex(task);
        const std::string field = "assignments." + agent;
        if (t < 0) throw MissionError(path, field, task, "unknown task");
        if (seen[t]++) throw MissionError(path, field, task, "task assigned twice");
        if (!canDo(mission.agents[a].capabilities, mission.tasks[t].capability)) {
          throw MissionError(path, field, task, "agent lacks capability '" +
                                                    mission.capabilities[mission.tasks[t].capability] + "'");
        }
        plan.assignments[a].push_back(t);
      }
    }
    for (std::size_t t = 0; t < seen.size(); ++t) {
      if (!seen[t]) throw MissionError(path, "assignments", mission.tasks[t].name, "task not assigned to any agent");
    }
    return plan;
  } catch (const YAML::Exception& e) {
    throw MissionError(path, "(structure)", e.mark.is_null() ? "" : "line " + std::to_string(e.mark.line + 1),
                       std::string("malformed plan: ") + e.what());
  }
}

}  // namespace glocal
