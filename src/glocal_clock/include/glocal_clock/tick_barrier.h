#pragma once
// The clock's barrier (paper section VI.A): tick t+1 starts only when the tick's leader (the
// environment) has closed tick t and every agent it told of a failure or an allocation round in
// t has reported that its negotiation is over. Negotiations hold the clock simply by delaying
// their agent's report, so the clock never advances during one; in a tick without a notice no
// agent has anything to report, so the clock waits for one message, not one per agent
// (docs/design.md §2). Before tick 0, every participant must report READY, and so must every
// observer: a node that only listens (a test checker, a recorder) and must not miss tick 0, but
// never holds a tick.
//
// In wall time (system `time: wall`, docs/design.md §16) the world does not stop for a
// negotiation: the barrier is then built with `Holds::LeaderOnly` and a tick waits for the
// leader's close alone; the agents it names in `awaited` (and the agents' reports) hold nothing.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace glocal_clock {

class TickBarrier {
 public:
  // What holds a started tick: the leader's close and the negotiations it awaits (lockstep), or
  // the leader's close only (wall time).
  enum class Holds { Negotiations, LeaderOnly };
  // `leader` and `agents` are the participants (all distinct); observers are neither.
  TickBarrier(const std::string& leader, const std::vector<std::string>& agents,
              const std::vector<std::string>& observers = {}, Holds holds = Holds::Negotiations);

  enum class Result { Ignored, Waiting, Complete };

  // A READY report before the start; Complete once all participants and observers are ready.
  Result ready(const std::string& participant);
  // An UPDATE (leaving = false) report for `tick`, or a LEAVING one (leaving = true).
  // - The leader's UPDATE closes the tick and names in `awaited` the agents whose UPDATE the
  //   tick still needs (names that are not, or no longer, participants are skipped).
  // - An agent's UPDATE counts once per tick, also when it comes before the leader's.
  // - LEAVING: the agent is out of the barrier, whatever `tick` says (the environment reports a
  //   dead agent gone in the tick it finds out); the leader cannot leave.
  // UPDATEs for other ticks than the current one, and reports from unknown or departed
  // participants, are Ignored. Before the start a LEAVING participant is no longer awaited for
  // READY (Complete when everybody else is ready). Complete when the tick's last outstanding
  // report came or its sender left; the barrier then moves to the next tick.
  Result report(const std::string& participant, std::uint32_t tick, bool leaving,
                const std::vector<std::string>& awaited = {});

  bool started() const { return started_; }
  std::uint32_t currentTick() const { return tick_; }
  // Start ticking (after READY and the initial plan); tick 0 becomes current.
  void start();
  // A clock that respawned picks up where its predecessor was: ticking, with `tick` current and
  // already closed by the leader, which awaited `awaited` (the environment's latched
  // tick_state); the agents' reports of `tick` are then given to report() as usual. Complete
  // when nobody is awaited: the barrier is then at tick + 1.
  Result resume(std::uint32_t tick, const std::vector<std::string>& awaited);
  const std::set<std::string>& participants() const { return participants_; }
  // Whom the current tick (or, before the start, tick 0) still waits for.
  std::set<std::string> outstanding() const;

 private:
  bool allReady() const;
  Result closeIfDone();

  std::string leader_;
  Holds holds_;
  std::set<std::string> participants_;  // the leader and the agents still in the mission
  std::set<std::string> observers_;
  std::set<std::string> observers_ready_;
  std::set<std::string> done_;     // READY before the start; UPDATE of the current tick after it
  bool leader_done_ = false;       // the leader's UPDATE of the current tick is in
  std::set<std::string> awaited_;  // named by it, still participants
  bool started_ = false;
  std::uint32_t tick_ = 0;
};

}  // namespace glocal_clock
