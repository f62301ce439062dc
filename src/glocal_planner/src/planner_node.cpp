#include "glocal_planner/planner_node.h"

#include <glocal_msgs/Plan.h>

#include "glocal_core/mission_error.h"
#include "glocal_core/plan.h"
#include "glocal_core/planning_problem.h"
#include "glocal_planner/ga_params_node.h"
#include "glocal_planner/mission_planner.h"
#include "glocal_ros/conversions.h"
#include "glocal_ros/params.h"

namespace glocal_planner {

namespace {
glocal_msgs::Plan makePlan(const glocal::Mission& mission, const glocal::PlanningProblem& problem, const GaParams& ga,
                           std::uint64_t plan_id) {
  glocal_msgs::Plan msg = glocal_ros::planToMsg(mission, planMission(mission, problem, ga, plan_id));
  msg.plan_id = plan_id;
  return msg;
}
}  // namespace

PlannerNode::PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& nh_private) : nh_(nh) {
  mission_ = glocal_ros::loadMissionParam(nh);
  ga_ = loadGaParamsFromServer(nh_private);
  // The run seed (launch arg `seed`) drives the planner too, so one seed fixes a whole run.
  ga_ = runGaParams(ga_, glocal_ros::requireSeed(nh));
  const glocal::RunConfig system = glocal_ros::loadSystemParams(nh);
  timing_ = glocal::ReplanTiming::of(system);
  loss_ = std::make_unique<glocal::MessageLoss>(system.message_loss, glocal_ros::requireSeed(nh), 1000);

  plan_pub_ = nh_.advertise<glocal_msgs::Plan>("plan", 4, /*latch=*/true);
  // Approach agents: the empty allocation, which the agents fill in the round of tick 0; no
  // request ever comes (docs/design.md §11).
  glocal_msgs::Plan initial = glocal_ros::planToMsg(mission_, initialPlan(mission_, system.approach, ga_));
  initial.plan_id = 0;
  ROS_INFO("planner: initial plan of %s: makespan %.1f s in %.3f s", mission_.name.c_str(), initial.makespan_s,
           initial.planning_wall_time_s);
  plan_pub_.publish(initial);
  // Watched for good: a re-plan needs the world state, and the planner has no "start" after which
  // its links are known to be up.
  link_watch_ = std::make_unique<glocal_ros::LinkWatch>(nh_, system.relink_check_s, "planner");
  link_watch_->watch(world_sub_, [this] {
    return nh_.subscribe("world_state", 4, &PlannerNode::onWorld, this, ros::TransportHints().tcpNoDelay());
  });
  replan_srv_ = nh_.advertiseService("request_replan", &PlannerNode::onRequest, this);
  worker_ = std::thread(&PlannerNode::workerLoop, this);
}

PlannerNode::~PlannerNode() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

// No re-plan comes before the first world state (a failure is announced with one), nor for a
// tick ahead of the mission; the requester retries one refused too early. With mutex_ held.
std::string PlannerNode::outOfTime(std::uint32_t tick) const {
  if (!latest_world_) return "refused: no world state yet";
  if (tick > latest_world_->tick + 1) {
    return "refused: tick " + std::to_string(tick) + " is ahead of the mission (world state " +
           std::to_string(latest_world_->tick) + ")";
  }
  return "";
}

bool PlannerNode::onRequest(
    ros::ServiceEvent<glocal_msgs::RequestReplan::Request, glocal_msgs::RequestReplan::Response>& event) {
  const auto& req = event.getRequest();
  auto& res = event.getResponse();
  // Only a mission agent or the environment asks, each in its own name.
  const bool own = req.requester == "environment" ? senders_.is(event.getCallerName(), "environment")
                                                  : mission_.agentIndex(req.requester) >= 0 &&
                                                        senders_.isAgent(event.getCallerName(), req.requester);
  if (!own) {
    GLOCAL_REFUSED("planner: refused request_replan for '%s' from %s", req.requester.c_str(),
                   event.getCallerName().c_str());
    res.accepted = false;
    res.message = "refused: '" + req.requester + "' asked from " + event.getCallerName();
    return true;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  res.message = outOfTime(req.tick);
  if (!res.message.empty()) {
    GLOCAL_REFUSED("planner: refused request_replan of tick %u: %s", req.tick, res.message.c_str());
    res.accepted = false;
    return true;
  }
  // A retry (its requester lost sight of the planner, or the environment took over from a dead
  // requester) of a request this planner already has: it is being computed or already out.
  const bool same = (request_ && request_->tick == req.tick) || static_cast<long long>(req.tick) <= last_served_tick_;
  if (same) {
    res.accepted = true;
    res.effective_tick = timing_.effectiveTick(req.tick);
    ROS_INFO("planner: re-plan of tick %u asked again by %s: %s", req.tick, req.requester.c_str(),
             request_ ? "being computed" : "already published");
    return true;
  }
  if (request_) {
    res.accepted = false;
    res.message = "a re-plan requested at tick " + std::to_string(request_->tick) + " is still being computed";
    return true;
  }
  // The world state after the request's tick is in already: the environment's planner lock must
  // stand behind the request (an accepted one occupies the planner until it is served).
  if (latest_world_->tick >= req.tick + 1 && !lockedFor(*latest_world_, req.tick)) {
    GLOCAL_REFUSED("planner: refused request_replan of tick %u: world state %u shows no planner lock for it", req.tick,
                   latest_world_->tick);
    res.accepted = false;
    res.message = "refused: no planner lock stands behind a re-plan of tick " + std::to_string(req.tick);
    return true;
  }
  Request r;
  r.tick = req.tick;
  r.effective_tick = timing_.effectiveTick(req.tick);
  request_ = r;
  res.accepted = true;
  res.effective_tick = r.effective_tick;
  ROS_INFO("planner: re-plan of tick %u requested by %s", req.tick, req.requester.c_str());
  if (latest_world_->tick >= r.tick + 1) planFrom(*latest_world_);
  return true;
}

void PlannerNode::onWorld(const ros::MessageEvent<const glocal_msgs::WorldState>& event) {
  if (!senders_.is(event.getPublisherName(), "environment")) {
    GLOCAL_REFUSED("planner: refused a world state from %s", event.getPublisherName().c_str());
    return;
  }
  const glocal_msgs::WorldState& world = *event.getMessage();
  if (loss_->drop()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  latest_world_ = world;
  // Agents stop one tick after the request (they learn of it from that tick's world state), so
  // the state at request + 1 is where they stand when the plan takes effect.
  if (!request_ || request_->world || world.tick < request_->tick + 1) return;
  planFrom(world);
}

// With mutex_ held. A request the environment's planner lock does not stand behind (the world
// state after it shows no pending re-plan of its tick) is dropped, not computed.
bool PlannerNode::lockedFor(const glocal_msgs::WorldState& world, std::uint32_t tick) {
  return world.replan_pending && world.replan_requested_tick == tick;
}

void PlannerNode::planFrom(const glocal_msgs::WorldState& world) {
  if (!lockedFor(world, request_->tick)) {
    ROS_WARN("planner: re-plan of tick %u dropped: world state %u shows no planner lock for it", request_->tick,
             world.tick);
    request_.reset();
    return;
  }
  request_->world = world;
  request_->plan_id = plans_made_++;  // only a plan computed takes an id: ids follow the served re-plans
  cv_.notify_one();
}

void PlannerNode::workerLoop() {
  for (;;) {
    Request job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return stopping_ || (request_ && request_->world); });
      if (stopping_) return;
      job = *request_;
    }
    try {
      // Agents drop their tasks while the re-plan is pending, so nothing stays in progress.
      const glocal::MissionProgress progress = glocal_ros::progressFromWorld(mission_, *job.world, false);
      glocal_msgs::Plan plan = makePlan(mission_, glocal::replanningProblem(mission_, progress), ga_, job.plan_id);
      plan.requested_tick = job.tick;
      plan.effective_tick = job.effective_tick;
      ROS_INFO("planner: re-plan %lu (from tick %u): makespan %.1f s in %.3f s, effective %s",
               static_cast<unsigned long>(job.plan_id), job.world->tick, plan.makespan_s, plan.planning_wall_time_s,
               job.effective_tick ? ("at tick " + std::to_string(job.effective_tick)).c_str() : "on arrival");
      {
        std::lock_guard<std::mutex> lock(mutex_);
        request_.reset();
        last_served_tick_ = job.tick;
      }
      plan_pub_.publish(plan);
    } catch (const std::exception& e) {
      ROS_FATAL("planner: cannot re-plan: %s", e.what());
      exit_code_ = glocal_ros::kBadInputExit;
      ros::shutdown();
      return;
    }
  }
}

}  // namespace glocal_planner
