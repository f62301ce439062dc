#pragma once
// glocal_sim: the whole system in one process, without ROS — the same cores the nodes run
// (AgentCore and Negotiator per agent, the Referee, the GA through planMission), driven in the
// order the ROS system runs them (docs/design.md "How a run flows"):
//   tick t: every live agent runs tick t (having seen world state t - 1) and reports;
//           the referee closes tick t (a failure, if due: the victim, then every survivor is
//           notified); world state t is broadcast; the survivors negotiate the failed agent's
//           pending tasks (helpers reply at once, from the round's snapshot); a planner call is
//           computed from world state request + 1 and takes effect as its ReplanTiming says.
// With the deterministic re-plan model and reply_policy all, a run gives the same result file as
// the ROS run of the same mission, parameters and seed (wall time aside). Messages take no time
// here: `first` sees every reply (as `all`), and in the real-time model a plan arrives at the
// tick after the state it was planned from — unless clock/max_rate_hz > 0: then it arrives
// ceil(GA wall time x max_rate_hz) ticks later (at least one), as through ROS, and the run is no
// longer deterministic.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glocal_agent/agent_session.h"
#include "glocal_agent/negotiator.h"
#include "glocal_core/mission.h"
#include "glocal_core/plan.h"
#include "glocal_core/planning_problem.h"
#include "glocal_core/replan_timing.h"
#include "glocal_core/run_config.h"
#include "glocal_environment/environment_session.h"
#include "glocal_planner/ga_params.h"

namespace glocal_sim {

class Simulator {
 public:
  // `config`: every run parameter, validated; `ga`: the planner's parameters as configured (the
  // run seed is combined with them as the planner node does).
  Simulator(const glocal::Mission& mission, const glocal::RunConfig& config, const glocal_planner::GaParams& ga,
            std::uint64_t seed);
  ~Simulator();

  // Runs the mission to its end. Throws std::runtime_error if it has not ended after
  // `max_ticks` ticks (a stalled protocol) and MissionError if a re-plan is infeasible.
  void run(std::uint32_t max_ticks = 1000000);

  const glocal_environment::Referee& referee() const { return session_->referee(); }
  // Wall time of each re-plan's GA run, in order [s] (in the real-time model, the re-plan's cost).
  const std::vector<double>& replanWallTimes() const { return replan_wall_s_; }
  // The result file's text (the environment's format), wall_time_s = the simulation's.
  std::string resultYaml(double wall_time_s) const;

 private:
  class Port;
  struct Request {
    std::uint32_t tick = 0;
    std::uint64_t plan_id = 0;
  };

  void offerPlan(const glocal::Plan& plan, std::uint64_t plan_id, std::uint32_t requested, std::uint32_t effective);
  glocal_agent::WorldView worldView(std::uint32_t tick) const;
  glocal::MissionProgress progress() const;
  void requestReplan(std::uint32_t tick);
  void computeReplan(std::uint32_t now);

  const glocal::Mission& mission_;
  glocal::RunConfig config_;
  glocal_planner::GaParams ga_;
  glocal::ReplanTiming timing_;
  std::unique_ptr<glocal_environment::EnvironmentSession> session_;  // the environment node's own
  std::vector<std::unique_ptr<Port>> ports_;                         // before the sessions that use them
  std::vector<std::unique_ptr<glocal_agent::AgentSession>> agents_;  // the agent nodes' own
  std::vector<std::optional<glocal_agent::NegotiationJob>> jobs_;    // queued by world state t, run after it
  std::vector<std::unique_ptr<glocal_agent::Negotiator>> negotiators_;
  std::optional<Request> request_;  // a planner call waiting for the state to plan from
  std::uint64_t plans_made_ = 1;    // plan 0 is the initial one
  // Real-time model with clock/max_rate_hz > 0: a computed plan arrives when the GA's wall time
  // at that clock rate has passed, as the planner node's would.
  struct Arrival {
    glocal::Plan plan;
    Request request;
    std::uint32_t at_tick = 0;
  };
  std::optional<Arrival> arriving_;
  std::vector<double> replan_wall_s_;
};

}  // namespace glocal_sim
