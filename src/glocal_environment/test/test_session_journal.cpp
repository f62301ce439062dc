// The environment's journal (session_journal.h): entries that read back exactly, a file that
// survives a kill in the middle of a line, and a session rebuilt from it that goes on exactly as
// the one that wrote it — at every point of a run with a failure, locks, a re-plan and a death.
// On the Referee tests' analytic world (referee_fixtures.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "glocal_environment/environment_session.h"
#include "glocal_environment/session_journal.h"
#include "referee_fixtures.h"

using namespace glocal_environment;
using namespace glocal_environment::fixtures;

namespace {
using Step = std::function<void(EnvironmentSession&)>;

void closeTick(EnvironmentSession& s, std::vector<AgentReport> reports, std::vector<std::string> told = {}) {
  for (auto& r : reports) ASSERT_TRUE(s.acceptReport(r)) << "agent " << r.agent << " tick " << r.tick;
  const auto out = s.closeTick(0.0);
  ASSERT_TRUE(out);
  s.announced(out->tick, told);
}

// A run as steps: ticks 0-14, a0 fails at 15 (config(1)), a1 and a2 lock tasks, a2 locks the
// planner (re-plan of tick 15, due at 20), the plan comes at 17, a2 crashes at 21, the end.
std::vector<Step> script() {
  std::vector<Step> steps;
  steps.push_back([](EnvironmentSession& s) { s.planArrived(0, 0, 0); });  // the initial plan: a planner start
  for (std::uint32_t t = 0; t <= 14; ++t) steps.push_back([t](EnvironmentSession& s) { closeTick(s, before(t)); });
  steps.push_back([](EnvironmentSession& s) { closeTick(s, before(15), {"a0", "a1", "a2"}); });
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.lockTask("a1", "t0", true).granted); });
  steps.push_back([](EnvironmentSession& s) { EXPECT_FALSE(s.lockTask("a2", "t0", true).granted); });
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.lockTask("a2", "t1", true).granted); });
  // The same call again (an agent whose call failed as the environment died makes it again).
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.lockTask("a2", "t1", true).granted); });
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.lockTask("a1", "t0", false).granted); });
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.lockPlanner("a2", true).started_replan); });
  for (std::uint32_t t = 16; t <= 17; ++t) steps.push_back([t](EnvironmentSession& s) { closeTick(s, after(t)); });
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.planArrived(1, 15, 20)); });
  for (std::uint32_t t = 18; t <= 20; ++t) steps.push_back([t](EnvironmentSession& s) { closeTick(s, after(t)); });
  steps.push_back([](EnvironmentSession& s) {
    AgentReport moved = report(2, 21, {0.1, 1.0 / 3.0}, {1}, {0});  // reals no decimal writes exactly
    moved.work_done_s = 0.7;
    EXPECT_TRUE(s.acceptReport(moved));
    EXPECT_TRUE(s.acceptReport(report(1, 21, {0, 200}, {}, {2})));  // a1 completes t2
  });
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.agentLeft(2, FailureCause::Crash)); });
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.closeTick(0.0)); });
  steps.push_back([](EnvironmentSession& s) { EXPECT_TRUE(s.finishEarly(2.5, "stalled at tick 22")); });
  return steps;
}

// Everything a session holds that its future depends on, as text.
std::string state(const glocal::Mission& m, const EnvironmentSession& s) {
  const Referee& r = s.referee();
  std::string out = resultToYaml(m, r.world(), r.result());
  const WorldSnapshot w = s.snapshot(r.lastClosedTick());
  out += "collecting " + std::to_string(r.collectingTick()) + " pending " + std::to_string(w.replan_pending) + " at " +
         std::to_string(w.replan_requested_tick) + " plan in " + std::to_string(r.planIn()) + " planner " +
         r.locks().plannerHolder() + " next failure " + std::to_string(r.nextFailureTick().value_or(0)) + " finished " +
         std::to_string(s.finished()) + " ticking " + std::to_string(s.ticking()) + " planner starts " +
         std::to_string(s.plannerStarts());
  for (const auto& a : w.agents) {
    out += a.latest ? " at " + std::to_string(a.latest->position.x) + "," + std::to_string(a.latest->position.y) : " -";
  }
  for (const char* t : {"t0", "t1", "t2", "t3"}) out += std::string(" ") + t + ":" + r.locks().taskHolder(t);
  if (const auto b = s.barrierState()) {
    out += " barrier " + std::to_string(b->tick);
    for (const auto& a : b->awaited) out += " " + a;
  }
  return out;
}

std::string tempPath(const char* name) { return ::testing::TempDir() + "/glocal_journal_" + name; }
}  // namespace

TEST(SessionJournal, EveryKindOfEntryReadsBackExactly) {
  JournalEntry r{JournalEntry::Kind::Report};
  r.report = report(2, 41, {0.1, -1e-300}, {3, 1}, {0});
  r.report.work_done_s = 1.0 / 3.0;
  r.report.mode = 2;
  const JournalEntry back = parseJournalLine(journalLine(r));
  EXPECT_EQ(back.report.position.x, 0.1);  // bit for bit, not to 6 digits
  EXPECT_EQ(back.report.position.y, -1e-300);
  EXPECT_EQ(back.report.work_done_s, 1.0 / 3.0);
  EXPECT_EQ(back.report.allocated, (std::vector<int>{3, 1}));
  EXPECT_EQ(back.report.completed_now, std::vector<int>{0});
  EXPECT_EQ(back.report.current_task, 3);
  EXPECT_EQ(back.report.tick, 41u);
  EXPECT_EQ(back.report.mode, 2);
  for (const char* line :
       {"P 7 15 20", "T 1 3 1", "T 0 2 0", "K 2 1", "L 1 crash", "L 0 hang", "X 9", "C", "N 15 3 0 1 2", "N 4 0",
        "D 2 15", "B 1 3 17", "L 2 navigation", "E 0x1.4p+1", "A 0x1.4p+1 stalled at tick 22 waiting for a1"}) {
    EXPECT_EQ(journalLine(parseJournalLine(line)), std::string(line));
  }
  EXPECT_EQ(*parseJournalLine("A 0x1p+0 stalled at tick 3").why, "stalled at tick 3");
  EXPECT_FALSE(parseJournalLine("E 0x1p+0").why);  // complete
  JournalEntry early{JournalEntry::Kind::End};
  early.why = "";  // ended early, with no words: still early
  EXPECT_EQ(*parseJournalLine(journalLine(early)).why, "");
}

TEST(SessionJournal, AMalformedEntryIsRefusedNamingTheLineAndWhatIsWrong) {
  for (const auto& [line, why] :
       std::vector<std::pair<std::string, std::string>>{{"R 0 x", "'x' is not an integer"},
                                                        {"Q 1", "unknown entry 'Q'"},
                                                        {"L 1 exploded", "unknown cause 'exploded'"},
                                                        {"T 1 2", "too few fields"},
                                                        {"C 3", "unexpected '3'"},
                                                        {"D 1", "too few fields"},
                                                        {"E 0x1p+0 why", "unexpected 'why'"},
                                                        {"P 1 -2 3", "'-2' is not an integer in"},
                                                        {"R 0 1 0x1p+0 nan? 0 -1 0 0 0", "'nan?' is not a number"}}) {
    try {
      parseJournalLine(line);
      ADD_FAILURE() << line << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("journal line '" + line + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
}

TEST(SessionJournal, ARespawnAtAnyPointGoesOnExactlyAsTheUndisturbedRun) {
  const auto m = mission();
  const std::vector<Step> steps = script();
  // The undisturbed run, and how long its journal was after each step.
  std::vector<std::string> journal;
  std::vector<std::size_t> length_after;
  EnvironmentSession undisturbed(m, config(1), 1, 0.0);
  undisturbed.journalTo([&](const std::string& line) { journal.push_back(line); });
  for (const Step& step : steps) {
    step(undisturbed);
    length_after.push_back(journal.size());
  }
  const std::string expected = state(m, undisturbed);
  // The script did what it says.
  EXPECT_NE(expected.find("{agent: a0, tick: 15, repaired_by: planner"), std::string::npos) << expected;
  EXPECT_NE(expected.find("{agent: a2, tick: 21, repaired_by: none, cause: crash"), std::string::npos) << expected;
  EXPECT_NE(expected.find("t2: {agent: a1, tick: 21"), std::string::npos) << expected;
  EXPECT_NE(expected.find("finished 1"), std::string::npos) << expected;
  // Killed after step k: a new session replays the journal so far, takes the steps after k, and
  // ends in the same state, with the same journal.
  for (std::size_t k = 0; k < steps.size(); ++k) {
    SCOPED_TRACE("respawned after step " + std::to_string(k));
    EnvironmentSession respawned(m, config(1), 1, 5.0);
    const std::vector<std::string> before_kill(journal.begin(), journal.begin() + length_after[k]);
    const Resumption resumed = respawned.replay(before_kill, 5.0);
    EXPECT_EQ(resumed.entries, length_after[k]);
    std::vector<std::string> continued = before_kill;
    respawned.journalTo([&](const std::string& line) { continued.push_back(line); });
    for (std::size_t i = k + 1; i < steps.size(); ++i) steps[i](respawned);
    EXPECT_EQ(state(m, respawned), expected);
    EXPECT_EQ(continued, journal);
  }
}

TEST(SessionJournal, AReplayTellsWhatWasLeftUndoneAndTheEnd) {
  const auto m = mission();
  std::vector<std::string> journal;
  EnvironmentSession s(m, config(1), 1, 0.0);
  s.journalTo([&](const std::string& line) { journal.push_back(line); });
  for (std::uint32_t t = 0; t <= 14; ++t) closeTick(s, before(t));
  for (auto& r : before(15)) s.acceptReport(r);
  ASSERT_TRUE(s.closeTick(0.0));  // a0 fails; killed before the notices went out
  {
    EnvironmentSession r(m, config(1), 1, 0.0);
    const Resumption resumed = r.replay(journal, 0.0);
    ASSERT_TRUE(resumed.unannounced);
    EXPECT_EQ(resumed.unannounced->tick, 15u);
    EXPECT_EQ(resumed.unannounced->failed_agent, 0);  // the same outcome, to announce again
    EXPECT_FALSE(resumed.result);
  }
  s.announced(15, {"a1", "a2"});
  ASSERT_TRUE(s.finish(4.0));
  EnvironmentSession r(m, config(1), 1, 0.0);
  const Resumption resumed = r.replay(journal, 0.0);
  EXPECT_FALSE(resumed.unannounced);
  ASSERT_TRUE(resumed.result);
  EXPECT_EQ(resumed.result->wall_time_s, 4.0);  // the result as it was written
  EXPECT_TRUE(resumed.result->aborted.empty());
  EXPECT_TRUE(r.finished());
  EXPECT_EQ(r.barrierState()->awaited, (std::vector<std::string>{"a1", "a2"}));
}

TEST(SessionJournal, AnUnservedReplanAndAPlannerLockGivenUpReplayToTheSameEnd) {
  const auto m = mission();
  for (const bool given_up : {false, true}) {
    SCOPED_TRACE(given_up ? "holder gives the lock up" : "the re-plan is never served");
    std::vector<std::string> journal;
    EnvironmentSession s(m, config(0), 1, 0.0);
    s.journalTo([&](const std::string& line) { journal.push_back(line); });
    for (std::uint32_t t = 0; t <= 2; ++t) closeTick(s, before(t));
    ASSERT_TRUE(s.lockPlanner("a1", true).started_replan);
    if (given_up) {
      EXPECT_TRUE(s.lockPlanner("a1", false).result.granted);  // K 1 0: aborts the mission
    } else {
      EXPECT_TRUE(s.abortUnservedReplan(2));  // X 2
    }
    for (auto& r : before(3)) s.acceptReport(r);
    const auto out = s.closeTick(0.0);
    ASSERT_TRUE(out && out->finished);
    EnvironmentSession r(m, config(0), 1, 0.0);
    r.replay(journal, 0.0);
    EXPECT_EQ(state(m, r), state(m, s));
    EXPECT_NE(state(m, r).find("aborted: the re-plan"), std::string::npos) << state(m, r);
  }
}

TEST(SessionJournal, AReplanWhoseRequesterDiedIsStillToFollowUpAfterTheReplay) {
  const auto m = mission();
  std::vector<std::string> journal;
  EnvironmentSession s(m, config(0), 1, 0.0);
  s.journalTo([&](const std::string& line) { journal.push_back(line); });
  for (std::uint32_t t = 0; t <= 2; ++t) closeTick(s, before(t));
  ASSERT_TRUE(s.lockPlanner("a2", true).started_replan);  // the re-plan of tick 2
  ASSERT_TRUE(s.agentLeft(2, FailureCause::Crash));       // its requester dies before the plan
  {
    EnvironmentSession r(m, config(0), 1, 0.0);
    EXPECT_EQ(r.replay(journal, 0.0).orphaned_replan, 2u);
  }
  ASSERT_TRUE(s.planArrived(3, 2, 7));  // served meanwhile: nothing to follow up
  EnvironmentSession r(m, config(0), 1, 0.0);
  EXPECT_FALSE(r.replay(journal, 0.0).orphaned_replan);
}

// Wall time: a respawn in the middle of a round that outlasts its tick still knows who has
// reported it over (D entries), so the round ends, and is classified, at the same tick.
TEST(SessionJournal, AWallTimeRoundUnderWaySurvivesARespawn) {
  const auto m = mission();
  glocal::RunConfig c = config(1);
  c.time = glocal::TimeMode::Wall;
  c.replan_model = glocal::ReplanModel::Realtime;
  std::vector<std::string> journal;
  EnvironmentSession s(m, c, 1, 0.0);
  s.journalTo([&](const std::string& line) { journal.push_back(line); });
  for (std::uint32_t t = 0; t <= 14; ++t) closeTick(s, before(t));
  closeTick(s, before(15), {"a1", "a2"});  // a0 fails: a1 and a2 are told
  EXPECT_TRUE(s.roundReported(1, 15));
  EXPECT_FALSE(s.roundReported(1, 15));  // once: no second entry
  EXPECT_FALSE(s.roundReported(7, 15));  // no such agent
  closeTick(s, after(16));
  EXPECT_EQ(journal.back(), "N 16 0");
  EXPECT_EQ(journal[journal.size() - 5], "D 1 15");  // then R, R, C and N of tick 16
  EnvironmentSession r(m, c, 1, 0.0);
  r.replay(journal, 0.0);
  EXPECT_TRUE(r.referee().roundOpen());  // a2 has not reported
  for (EnvironmentSession* x : {&s, &r}) {
    EXPECT_TRUE(x->roundReported(2, 15));
    closeTick(*x, after(17));
  }
  EXPECT_EQ(state(m, r), state(m, s));
  EXPECT_NE(state(m, s).find("repaired_by: agents, cause: injected, kind: full, time_s: 15.0, repaired_tick: 17"),
            std::string::npos)
      << state(m, s);
}

TEST(SessionJournal, AJournalThisSessionDoesNotTakeAsItsPredecessorDidIsRefused) {
  const auto m = mission();
  std::vector<std::string> journal;
  EnvironmentSession s(m, config(1), 1, 0.0);
  s.journalTo([&](const std::string& line) { journal.push_back(line); });
  for (std::uint32_t t = 0; t <= 2; ++t) closeTick(s, before(t));
  journal.insert(journal.begin() + 4, journal[0]);  // tick 0's first state again, now at tick 1
  EnvironmentSession r(m, config(1), 1, 0.0);
  try {
    r.replay(journal, 0.0);
    FAIL() << "replayed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("entry 5: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not taken"), std::string::npos) << e.what();
  }
}

TEST(JournalFile, AFileIsThisRunsOrStartedAnewAndAnUnfinishedLastLineIsDropped) {
  const std::string path = tempPath("file");
  std::remove(path.c_str());
  {
    JournalFile first(path, "run_a", 100.5);
    EXPECT_TRUE(first.previous().empty());  // a first start
    EXPECT_TRUE(first.append("C"));
    EXPECT_TRUE(first.append("N 0 0"));
  }
  {
    std::ofstream torn(path, std::ios::app);
    torn << "R 0 1 0x1p+0";  // killed in the middle of a write
  }
  {
    JournalFile respawned(path, "run_a", 200.0);
    EXPECT_EQ(respawned.previous(), (std::vector<std::string>{"C", "N 0 0"}));
    EXPECT_EQ(respawned.startedS(), 100.5);  // the first start's, not its own
    EXPECT_TRUE(respawned.append("C"));
  }
  {
    JournalFile again(path, "run_a", 300.0);
    EXPECT_EQ(again.previous(), (std::vector<std::string>{"C", "N 0 0", "C"}));  // the torn line is gone
  }
  JournalFile other(path, "run_b", 400.0);  // another launch's file: not replayed
  EXPECT_TRUE(other.previous().empty());
  EXPECT_EQ(other.startedS(), 400.0);
  std::remove(path.c_str());
}

TEST(JournalFile, AnUnwritablePathIsAnErrorNamingIt) {
  try {
    JournalFile f("/nonexistent_dir/journal", "run", 0.0);
    FAIL() << "opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/journal"), std::string::npos) << e.what();
  }
}
