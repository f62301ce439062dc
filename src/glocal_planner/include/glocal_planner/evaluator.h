#pragma once
// Objective of a chromosome straight from its genes: one pass, table look-ups, no allocation. For
// the paper's problem the objective is the makespan; in general it is makespan_weight * makespan +
// sum_weight * (sum of every planning agent's route time), with routes ending at the nearest depot
// when the problem has depots (glocal::routeTime is the reference, docs/design.md §14).
#include "glocal_core/planning_problem.h"
#include "glocal_core/travel_table.h"
#include "glocal_planner/chromosome.h"
#include "glocal_planner/mutations.h"

namespace glocal_planner {

class Evaluator {
 public:
  explicit Evaluator(const glocal::PlanningProblem& problem);

  double objective(const Genes& genes) const;
  const glocal::TravelTable& table() const { return table_; }

  // Incremental evaluation, given the agent gene positions. times has one entry per planning
  // agent: its route time, its empty-route time for an agent without a gene. timeRoutes fills it
  // from scratch; retime re-times only the routes `change` names (everything when change.all).
  // Both return the objective, bit-identical to objective() for the paper's problem: every route is
  // summed in the same order, and the maximum does not depend on the order.
  double timeRoutes(const Genes& genes, const Starts& starts, double* times) const;
  double retime(const Genes& genes, const Starts& starts, double* times, const Change& change) const;

  // A lower bound on the objective of an agent shrink's child, from its sketch and the parent's
  // route times, in time linear in the segments (evaluator_bound.cpp). Only where
  // canBound(): the paper's problem at one speed, whose objective is the largest route time.
  bool canBound() const { return fast_ && paper_; }
  double shrinkBound(const Mutator::Sketch& sketch, const Genes& parent, const Starts& parent_starts,
                     const double* parent_times) const;

 private:
  // Time of the route whose agent gene is genes[begin], its tasks up to genes[end).
  double routeTime(const Genes& genes, int begin, int end) const;
  double combine(const double* times) const;  // the objective of route times
  // timeRoutes when agents drive at their own speeds: route by route with glocal::routeTime.
  double timeRoutesOneByOne(const Genes& genes, const Starts& starts, double* times) const;

  const glocal::PlanningProblem& problem_;
  glocal::TravelTable table_;
  GeneCodec codec_;
  std::size_t nodes_;
  // The table below times routes only when every agent drives at v_max; otherwise each route is
  // timed by glocal::routeTime (agent-specific speeds, slower).
  bool fast_;
  bool has_end_;  // routes end with a drive (home, or to the nearest depot)
  bool paper_;    // the paper's problem: objective() may take the makespan loop
  // leg_[from * nodes_ + task] = travel time from `from` to `task` + the task's duration: one
  // look-up per gene. Summed exactly as travel + duration, so results stay bit-identical.
  std::vector<double> leg_;
  std::vector<double> home_leg_;  // agent a's drive at the end (TravelTable::endTime), per (task or start node, agent)
  std::vector<double> empty_time_;  // per agent: its route time with no free task
  // Per gene: 1 for a task gene, 0 for an agent gene. An agent gene's column of leg_ holds its ready
  // time, so x * keep + leg is x + leg on a task gene and the ready time on an agent gene.
  std::vector<double> keep_;
  // timeRoutes' scratch: the running route time after each gene. The one mutable member: an
  // Evaluator serves one planning thread (each plan() builds its own).
  mutable std::vector<double> prefix_;
  // Largest route time of any agent with no free tasks (task in progress, or the way home).
  // An agent's route time never drops below its empty-route time (triangle inequality), so agents
  // missing from the chromosome are covered by this floor.
  double idle_floor_ = 0.0;
};

}  // namespace glocal_planner
