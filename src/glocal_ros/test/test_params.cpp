// Required-parameter helpers: a missing, wrongly typed or invalid parameter is an error naming the
// fully resolved parameter, never a silent default.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include "glocal_ros/params.h"

using namespace glocal_ros;

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

// The run namespace of this test (the launch file puts it under /run).
ros::NodeHandle run() { return ros::NodeHandle(); }

void setLookaheadKeys(ros::NodeHandle& nh, double share, const std::string& seed) {
  nh.setParam("agent/strategy_lookahead_share", share);
  nh.setParam("agent/strategy_lookahead_seed", seed);
}
}  // namespace

TEST(RequireParams, ReadsEachType) {
  ros::NodeHandle nh = run();
  nh.setParam("p/real", 2.5);
  nh.setParam("p/integer", 7);
  nh.setParam("p/flag", true);
  nh.setParam("p/text", std::string("hello"));
  nh.setParam("p/list", std::vector<std::string>{"a", "b"});
  EXPECT_EQ(requireDouble(nh, "p/real"), 2.5);
  EXPECT_EQ(requireDouble(nh, "p/integer"), 7.0);  // YAML "7" where a real is asked for
  EXPECT_EQ(requireInt(nh, "p/integer"), 7);
  EXPECT_TRUE(requireBool(nh, "p/flag"));
  EXPECT_EQ(requireString(nh, "p/text"), "hello");
  EXPECT_EQ(requireStringList(nh, "p/list"), (std::vector<std::string>{"a", "b"}));
}

TEST(RequireParams, MissingParameterNamesItsResolvedName) {
  ros::NodeHandle nh = run();
  EXPECT_EQ(errorOf([&] { requireDouble(nh, "p/absent"); }), "param /run/p/absent: required parameter is missing");
  EXPECT_EQ(errorOf([&] { requireInt(nh, "p/absent"); }), "param /run/p/absent: required parameter is missing");
  EXPECT_EQ(errorOf([&] { requireString(nh, "p/absent"); }), "param /run/p/absent: required parameter is missing");
}

TEST(RequireParams, WrongTypeIsAnError) {
  ros::NodeHandle nh = run();
  nh.setParam("q/text", std::string("five"));
  nh.setParam("q/real", 1.5);
  EXPECT_EQ(errorOf([&] { requireInt(nh, "q/text"); }), "param /run/q/text: must be an integer");
  EXPECT_EQ(errorOf([&] { requireDouble(nh, "q/text"); }), "param /run/q/text: must be a number");
  EXPECT_EQ(errorOf([&] { requireInt(nh, "q/real"); }), "param /run/q/real: must be an integer");
  EXPECT_EQ(errorOf([&] { requireStringList(nh, "q/text"); }), "param /run/q/text: must be a list of strings");
}

TEST(RequireParams, SeedMustBeNonNegative) {
  ros::NodeHandle nh = run();
  nh.setParam("seed", 42);
  EXPECT_EQ(requireSeed(nh), 42u);
  nh.setParam("seed", -3);
  EXPECT_EQ(errorOf([&] { requireSeed(nh); }), "param /run/seed = '-3': must be >= 0");
}

TEST(RequireParams, SystemParamsAreValidatedWithTheirResolvedNames) {
  ros::NodeHandle nh = run();
  nh.setParam("approach", std::string("glocal"));
  nh.setParam("tick_s", 0.5);
  nh.setParam("replan_model", std::string("realtime"));
  nh.setParam("replan_ticks", 9);
  nh.setParam("message_loss", 0.05);
  nh.setParam("resend_s", 0.2);
  nh.setParam("relink_check_s", 3.5);
  nh.setParam("time", std::string("wall"));
  nh.setParam("time_scale", 4);  // an integer where a real is asked for
  nh.setParam("motion", std::string("navigation"));
  const glocal::RunConfig c = loadSystemParams(nh);
  EXPECT_EQ(c.time, glocal::TimeMode::Wall);
  EXPECT_EQ(c.time_scale, 4.0);
  EXPECT_EQ(c.motion, glocal::Motion::Navigation);
  EXPECT_EQ(c.message_loss, 0.05);
  EXPECT_EQ(c.resend_s, 0.2);
  EXPECT_EQ(c.relink_check_s, 3.5);
  EXPECT_EQ(c.approach, glocal::Approach::Glocal);
  EXPECT_EQ(c.tick_s, 0.5);
  EXPECT_EQ(c.replan_model, glocal::ReplanModel::Realtime);
  EXPECT_EQ(c.replan_ticks, 9);
  nh.setParam("replan_ticks", 1);
  EXPECT_EQ(errorOf([&] { loadSystemParams(nh); }).rfind("param /run/replan_ticks = '1': must be >= 2", 0), 0u);
  nh.setParam("replan_ticks", 5);
  nh.setParam("approach", std::string("magic"));
  EXPECT_EQ(errorOf([&] { loadSystemParams(nh); }).rfind("param /run/approach = 'magic'", 0), 0u);
  nh.deleteParam("approach");
  EXPECT_EQ(errorOf([&] { loadSystemParams(nh); }), "param /run/approach: required parameter is missing");
}

TEST(RequireParams, TablesReadEverySectionKeyByType) {
  ros::NodeHandle nh = run();
  nh.setParam("agent/reply_policy", std::string("first"));
  nh.setParam("agent/reply_timeout_s", 2);  // an integer where a real is asked for
  nh.setParam("agent/willingness", -0.25);
  std::map<std::string, double> by_agent{{"a1", 0.5}};
  nh.setParam("agent/willingness_by_agent", by_agent);
  nh.setParam("agent/heartbeat_period_s", 0.25);
  nh.setParam("agent/help_resend_s", 0.75);
  nh.setParam("agent/replan_retries", 3);
  nh.setParam("agent/replan_retry_s", 0.5);
  nh.setParam("agent/replan_timeout_s", 20.0);
  nh.setParam("agent/seeded_reply_delay_s", 0.02);
  nh.setParam("agent/seeded_check_s", 0.004);
  nh.setParam("agent/replan_strategy", std::string("task_count"));
  nh.setParam("agent/strategy_max_tasks", 7);
  nh.setParam("agent/strategy_max_degradation", 0.2);
  nh.setParam("agent/strategy_planner_factor", 1.5);
  setLookaheadKeys(nh, 1.0, "own");  // read in TheLookaheadKeys
  nh.setParam("agent/expected_replan_ticks", 12);
  nh.setParam("agent/won_task_insertion", std::string("append"));
  nh.setParam("agent/reply_state", std::string("live"));
  nh.setParam("agent/goal_failures", 2);
  nh.setParam("agent/pose_timeout_s", 1.5);
  glocal::RunConfig c;
  loadAgentParams(nh, c, {"a0", "a1"});
  EXPECT_EQ(c.seeded_reply_delay_s, 0.02);
  EXPECT_EQ(c.seeded_check_s, 0.004);
  EXPECT_EQ(c.replan_strategy, glocal::ReplanStrategy::TaskCount);
  EXPECT_EQ(c.strategy_max_tasks, 7);
  EXPECT_EQ(c.strategy_max_degradation, 0.2);
  EXPECT_EQ(c.strategy_planner_factor, 1.5);
  EXPECT_EQ(c.expected_replan_ticks, 12);
  EXPECT_EQ(c.won_task_insertion, glocal::WonTaskInsertion::Append);
  EXPECT_EQ(c.reply_state, glocal::ReplyState::Live);
  EXPECT_EQ(c.goal_failures, 2);
  EXPECT_EQ(c.pose_timeout_s, 1.5);
  EXPECT_EQ(c.reply_policy, glocal::ReplyPolicy::First);
  EXPECT_EQ(c.reply_timeout_s, 2.0);
  EXPECT_EQ(c.willingness, -0.25);
  EXPECT_EQ(c.willingness_by_agent, by_agent);
  EXPECT_EQ(c.heartbeat_period_s, 0.25);
  EXPECT_EQ(c.help_resend_s, 0.75);
  EXPECT_EQ(c.replan_retries, 3);
  EXPECT_EQ(c.replan_retry_s, 0.5);
  EXPECT_EQ(c.replan_timeout_s, 20.0);
  nh.setParam("agent/reply_policy", std::string("sometimes"));
  EXPECT_EQ(errorOf([&] { loadAgentParams(nh, c, {"a0", "a1"}); }),
            "param /run/agent/reply_policy = 'sometimes': must be all | first | first_seeded");
  nh.setParam("agent/reply_policy", std::string("all"));
  nh.setParam("agent/reply_state", std::string("stale"));
  EXPECT_EQ(errorOf([&] {
              loadAgentParams(nh, c, {"a0", "a1"});
            }),
            "param /run/agent/reply_state = 'stale': must be snapshot | live");
  nh.setParam("agent/reply_state", std::string("live"));
  EXPECT_EQ(errorOf([&] { loadAgentParams(nh, c, {"a0"}); }).rfind("param /run/agent/willingness_by_agent/a1", 0), 0u);
  nh.deleteParam("agent/willingness");
  EXPECT_EQ(errorOf([&] { loadAgentParams(nh, c, {"a0", "a1"}); }), "param /run/agent/willingness: required parameter is missing");
}

TEST(RequireParams, TheLookaheadKeys) {
  ros::NodeHandle nh = run();  // the other agent/ keys as the test above left them, w_i restored
  nh.setParam("agent/willingness", 0.0);
  nh.setParam("agent/replan_strategy", std::string("lookahead"));
  setLookaheadKeys(nh, 0.25, "planner");
  glocal::RunConfig c;
  loadAgentParams(nh, c, {"a0", "a1"});
  EXPECT_EQ(c.replan_strategy, glocal::ReplanStrategy::Lookahead);
  EXPECT_EQ(c.strategy_lookahead_share, 0.25);
  EXPECT_EQ(c.strategy_lookahead_seed, glocal::LookaheadSeed::Planner);
  nh.setParam("agent/strategy_lookahead_share", 0.0);
  EXPECT_NE(errorOf([&] {
              loadAgentParams(nh, c, {"a0", "a1"});
            }).find("agent/strategy_lookahead_share"),
            std::string::npos);
  nh.setParam("agent/strategy_lookahead_share", 1.0);
  nh.setParam("agent/strategy_lookahead_seed", std::string("mine"));
  EXPECT_EQ(errorOf([&] {
              loadAgentParams(nh, c, {"a0", "a1"});
            }),
            "param /run/agent/strategy_lookahead_seed = 'mine': must be own | planner");
}

TEST(RequireParams, BadParamNamesKeyValueAndReason) {
  ros::NodeHandle nh = run();
  EXPECT_EQ(errorOf([&] { badParam(nh, "x", "3", "too big"); }), "param /run/x = '3': too big");
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "glocal_ros_params_test");
  ros::NodeHandle nh;  // starts the node (connects to the test's master)
  return RUN_ALL_TESTS();
}
