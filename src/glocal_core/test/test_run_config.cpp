#include <gtest/gtest.h>

#include <limits>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "glocal_core/run_config.h"

using namespace glocal;

namespace {
std::string expectInvalid(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}
}  // namespace

TEST(RunConfig, CommittedDefaultsAreValid) {
  const RunConfig c = loadRunConfig(std::string(GLOCAL_MISSIONS_DIR) + "/..", "");
  EXPECT_EQ(c.tick_s, 1.0);
  EXPECT_EQ(c.replan_model, ReplanModel::Deterministic);
  EXPECT_EQ(c.reply_policy, ReplyPolicy::All);
  EXPECT_EQ(c.reply_timeout_s, 5.0);
  EXPECT_EQ(c.failure_window_low, 0.2);
  EXPECT_EQ(c.failure_window_high, 0.8);
  EXPECT_EQ(c.local_repair_ticks, 3);
  EXPECT_EQ(c.agent_timeout_s, 5.0);
  EXPECT_EQ(c.heartbeat_period_s, 0.5);
  EXPECT_EQ(c.help_resend_s, 1.0);
  EXPECT_EQ(c.replan_retries, 5);
  EXPECT_EQ(c.time, TimeMode::Lockstep);
  EXPECT_EQ(c.time_scale, 1.0);
  EXPECT_NO_THROW(validateSystem(c));
  EXPECT_NO_THROW(validateAgent(c, {"agent_0"}));
  EXPECT_NO_THROW(validateEnvironment(c, 10));
  EXPECT_NO_THROW(validateClock(c));
}

TEST(RunConfig, RulesNameKeyAndValue) {
  RunConfig c;
  c.tick_s = -1;
  EXPECT_EQ(expectInvalid([&] { validateSystem(c); }).rfind("tick_s = '-1.0'", 0), 0u);
  c = RunConfig{};
  c.replan_ticks = 1;
  EXPECT_NE(expectInvalid([&] { validateSystem(c); }).find("replan_ticks = '1'"), std::string::npos);
  EXPECT_EQ(expectInvalid([&] { parseReplyPolicy("agent/reply_policy", "some"); }),
            "agent/reply_policy = 'some': must be all | first | first_seeded");
  EXPECT_EQ(expectInvalid([&] { parseApproach("approach", "magic"); }), "approach = 'magic': must be glocal | planner | agents | adaptive");
  EXPECT_EQ(expectInvalid([&] { parseReplanModel("replan_model", "psychic"); }),
            "replan_model = 'psychic': must be deterministic | realtime");
  EXPECT_EQ(parseReplyPolicy("k", "first"), ReplyPolicy::First);
  EXPECT_EQ(parseApproach("k", "planner"), Approach::Planner);
  EXPECT_EQ(parseReplanModel("k", "realtime"), ReplanModel::Realtime);
  EXPECT_STREQ(name(Approach::Glocal), "glocal");
  EXPECT_STREQ(name(ReplanModel::Realtime), "realtime");
  EXPECT_STREQ(name(ReplyPolicy::First), "first");
  c = RunConfig{};
  c.willingness_by_agent["ghost"] = 0.5;
  EXPECT_NE(expectInvalid([&] { validateAgent(c, {"agent_0"}); }).find("no agent 'ghost'"), std::string::npos);
  c = RunConfig{};
  c.failures = 10;
  EXPECT_NE(expectInvalid([&] { validateEnvironment(c, 10); }).find("environment/failures = '10'"), std::string::npos);
}

TEST(RunConfig, WallTimeNeedsTheRealtimeReplanModelAnUnpacedClockAndAPositiveScale) {
  EXPECT_EQ(expectInvalid([&] { parseTimeMode("time", "sidereal"); }), "time = 'sidereal': must be lockstep | wall");
  EXPECT_EQ(parseTimeMode("time", "wall"), TimeMode::Wall);
  EXPECT_STREQ(name(TimeMode::Lockstep), "lockstep");
  RunConfig c;
  c.time = TimeMode::Wall;  // with the default deterministic model
  EXPECT_EQ(expectInvalid([&] { validateSystem(c); }),
            "replan_model = 'deterministic': must be realtime with time: wall (nothing waits for a plan)");
  c.replan_model = ReplanModel::Realtime;
  EXPECT_NO_THROW(validateSystem(c));
  for (double bad : {0.0, -2.0, std::numeric_limits<double>::infinity()}) {
    c.time_scale = bad;
    EXPECT_EQ(expectInvalid([&] { validateSystem(c); }).rfind("time_scale = '", 0), 0u) << bad;
  }
  c.time_scale = 4.0;
  c.max_rate_hz = 10.0;
  EXPECT_EQ(expectInvalid([&] { validateClock(c); }),
            "clock/max_rate_hz = '10.0': must be 0 with time: wall (ticks come every tick_s / time_scale)");
  c.time = TimeMode::Lockstep;
  EXPECT_NO_THROW(validateClock(c));  // the real-time model's pacing, as before
}

TEST(RunConfig, FaultAndTimingRulesNameKeyAndValue) {
  RunConfig c;
  // The fault-handling keys (docs/faults.md).
  const std::vector<std::pair<std::function<void(RunConfig&)>, std::string>> fault_keys = {
      {[](RunConfig& k) { k.heartbeat_period_s = 0; }, "agent/heartbeat_period_s = '0.0'"},
      {[](RunConfig& k) { k.help_resend_s = -1; }, "agent/help_resend_s = '-1.0'"},
      {[](RunConfig& k) { k.replan_retries = -1; }, "agent/replan_retries = '-1'"},
      {[](RunConfig& k) { k.replan_retry_s = -0.5; }, "agent/replan_retry_s = '-0.5'"},
      {[](RunConfig& k) { k.replan_timeout_s = 0; }, "agent/replan_timeout_s = '0.0'"},
  };
  for (const auto& [breakIt, expected] : fault_keys) {
    c = RunConfig{};
    breakIt(c);
    EXPECT_NE(expectInvalid([&] { validateAgent(c, {"agent_0"}); }).find(expected), std::string::npos) << expected;
  }
  c = RunConfig{};
  c.message_loss = 1.0;
  EXPECT_NE(expectInvalid([&] { validateSystem(c); }).find("message_loss = '1.0': must be in [0, 1)"), std::string::npos);
  c = RunConfig{};
  c.resend_s = 0;
  EXPECT_NE(expectInvalid([&] { validateSystem(c); }).find("resend_s = '0.0'"), std::string::npos);
  c = RunConfig{};
  c.relink_check_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(expectInvalid([&] { validateSystem(c); }).find("relink_check_s = '.inf': must be > 0 seconds"), std::string::npos);
  c = RunConfig{};
  c.agent_timeout_s = -1;
  EXPECT_NE(expectInvalid([&] { validateEnvironment(c, 10); }).find("environment/agent_timeout_s = '-1.0'"),
            std::string::npos);
  for (double zero_or_less : {0.0, -0.5}) {  // a watchdog of no time would fire at once
    c = RunConfig{};
    c.stall_timeout_s = zero_or_less;
    EXPECT_NE(expectInvalid([&] { validateEnvironment(c, 10); }).find("environment/stall_timeout_s = '"), std::string::npos);
    c = RunConfig{};
    c.agent_timeout_s = zero_or_less;
    EXPECT_NE(expectInvalid([&] { validateEnvironment(c, 10); }).find("environment/agent_timeout_s = '"), std::string::npos);
  }
  c = RunConfig{};
  c.world_keyframe_period_ticks = 0;  // a keyframe every 0 ticks means nothing
  EXPECT_NE(expectInvalid([&] {
              validateEnvironment(c, 10);
            }).find("environment/world_keyframe_period_ticks = '0': must be >= 1 tick"),
            std::string::npos);
  c.world_keyframe_period_ticks = 1;
  EXPECT_NO_THROW(validateEnvironment(c, 10));
}

TEST(RunConfig, WillingnessAndClockRulesNameKeyAndValue) {
  RunConfig c;
  for (double w : {-1.0, -0.5, 0.0, 1.0}) {  // eq. 4's whole range, the unwilling end included
    c = RunConfig{};
    c.willingness = w;
    EXPECT_NO_THROW(validateAgent(c, {"agent_0"})) << w;
  }
  for (double w : {-1.5, 1.5}) {
    c = RunConfig{};
    c.willingness = w;
    EXPECT_NE(expectInvalid([&] { validateAgent(c, {"agent_0"}); }).find("agent/willingness = '"), std::string::npos) << w;
  }
  c = RunConfig{};
  c.max_rate_hz = -3;
  EXPECT_NE(expectInvalid([&] { validateClock(c); }).find("clock/max_rate_hz"), std::string::npos);
}

TEST(RunConfig, AdaptiveNeedsRepliesFromTheSnapshot) {
  RunConfig c;
  c.reply_state = ReplyState::Live;
  EXPECT_NO_THROW(validateAgent(c, {"agent_0"}));  // glocal: an ablation
  c.approach = Approach::Adaptive;
  EXPECT_NE(expectInvalid([&] { validateAgent(c, {"agent_0"}); }).find("agent/reply_state = 'live'"),
            std::string::npos);
}

TEST(RunConfig, TheLookaheadNeedsLockstep) {
  RunConfig c;
  c.replan_strategy = ReplanStrategy::Lookahead;
  c.time = TimeMode::Wall;
  EXPECT_NO_THROW(validateAgent(c, {"agent_0"}));  // glocal: the rule is not used
  c.approach = Approach::Adaptive;
  EXPECT_NE(expectInvalid([&] { validateAgent(c, {"agent_0"}); }).find("agent/replan_strategy = 'lookahead'"),
            std::string::npos);
  c.time = TimeMode::Lockstep;
  EXPECT_NO_THROW(validateAgent(c, {"agent_0"}));
  c.time = TimeMode::Wall;
  c.replan_strategy = ReplanStrategy::Latency;
  EXPECT_NO_THROW(validateAgent(c, {"agent_0"}));
}

TEST(RunConfig, OverlayOverridesAndUnknownKeysFail) {
  const std::string dir = std::string(GLOCAL_MISSIONS_DIR) + "/..";
  const std::string overlay = ::testing::TempDir() + "glocal_overlay.yaml";
  std::ofstream(overlay) << "replan_ticks: 9\nagent: {reply_policy: first, willingness_by_agent: {agent_1: -0.5}}\n"
                            "planner: {generations: 10}\n";
  const RunConfig c = loadRunConfig(dir, overlay);
  EXPECT_EQ(c.replan_ticks, 9);
  EXPECT_EQ(c.reply_policy, ReplyPolicy::First);
  EXPECT_EQ(c.willingness_by_agent.at("agent_1"), -0.5);
  EXPECT_EQ(c.tick_s, 1.0);  // untouched default
  std::ofstream(overlay) << "agent: {reply_timout_s: 2}\n";
  const std::string why = expectInvalid([&] { loadRunConfig(dir, overlay); });
  EXPECT_NE(why.find(overlay), std::string::npos);
  EXPECT_NE(why.find("agent/reply_timout_s"), std::string::npos);
  std::ofstream(overlay) << "tick_s: fast\n";
  EXPECT_NE(expectInvalid([&] { loadRunConfig(dir, overlay); }).find("tick_s = 'fast'"), std::string::npos);
  std::ofstream(overlay) << "agent: {reply_policy: sometimes}\n";
  EXPECT_EQ(expectInvalid([&] { loadRunConfig(dir, overlay); }),
            overlay + ": agent/reply_policy = 'sometimes': must be all | first | first_seeded");
  std::ofstream(overlay) << "agent: {won_task_insertion: append, reply_state: live}\n";
  const RunConfig ablated = loadRunConfig(dir, overlay);
  EXPECT_EQ(ablated.won_task_insertion, WonTaskInsertion::Append);
  EXPECT_EQ(ablated.reply_state, ReplyState::Live);
  EXPECT_EQ(c.won_task_insertion, WonTaskInsertion::Cheapest);  // the defaults
  EXPECT_EQ(c.reply_state, ReplyState::Snapshot);
  std::ofstream(overlay) << "agent: {won_task_insertion: middle}\n";
  EXPECT_EQ(expectInvalid([&] { loadRunConfig(dir, overlay); }),
            overlay + ": agent/won_task_insertion = 'middle': must be cheapest | append");
  std::ofstream(overlay) << "agent: {reply_state: stale}\n";
  EXPECT_EQ(expectInvalid([&] { loadRunConfig(dir, overlay); }),
            overlay + ": agent/reply_state = 'stale': must be snapshot | live");
  std::ofstream(overlay) << "replan_model: psychic\n";
  EXPECT_EQ(expectInvalid([&] { loadRunConfig(dir, overlay); }),
            overlay + ": replan_model = 'psychic': must be deterministic | realtime");
  std::remove(overlay.c_str());
}

TEST(RunConfig, EveryKeyOfEveryDefaultsFileIsRequired) {
  // For each key line of the committed defaults (config/system, agent, environment, clock),
  // a copy of config/ without that line is rejected with the file and the key named.
  const std::string committed = std::string(GLOCAL_MISSIONS_DIR) + "/..";
  const std::string copy = ::testing::TempDir() + "glocal_defaults_copy";
  const std::vector<std::string> files = {"system", "agent", "environment", "clock"};
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  };
  auto write = [](const std::string& path, const std::vector<std::string>& lines, int skip) {
    std::ofstream out(path);
    for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
      if (i != skip) out << lines[i] << "\n";
    }
  };
  std::system(("mkdir -p " + copy).c_str());
  int checked_keys = 0;
  for (const auto& victim : files) {
    const auto lines = read(committed + "/" + victim + ".yaml");
    for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
      const std::string& line = lines[i];
      if (line.empty() || line[0] == '#' || line[0] == ' ' || line.find(':') == std::string::npos) continue;
      const std::string key = line.substr(0, line.find(':'));
      for (const auto& f : files) write(copy + "/" + f + ".yaml", read(committed + "/" + f + ".yaml"), f == victim ? i : -1);
      const std::string why = expectInvalid([&] { loadRunConfig(copy, ""); });
      EXPECT_NE(why.find(copy + "/" + victim + ".yaml"), std::string::npos) << why;
      EXPECT_NE(why.find(key), std::string::npos) << victim << ".yaml without " << key << ": " << why;
      EXPECT_NE(why.find("missing"), std::string::npos) << why;
      ++checked_keys;
    }
  }
  // 9 run-wide + 22 agent + 9 environment + 2 clock keys.
  EXPECT_EQ(checked_keys, 42);
  std::system(("rm -rf " + copy).c_str());
}
