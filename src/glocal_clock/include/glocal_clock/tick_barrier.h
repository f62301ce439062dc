#pragma once
// The clock's barrier (paper section VI.A): tick t+1 starts only when every participant still in
// the mission (live agents and the environment) has reported that it is done with tick t.
// Negotiations hold the clock simply by delaying their agent's report, so the clock never
// advances during one. Before tick 0, every participant must report READY, and so must every
// observer: a node that only listens (a test checker, a recorder) and must not miss tick 0, but
// never holds a tick.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace glocal_clock {

class TickBarrier {
 public:
  explicit TickBarrier(const std::vector<std::string>& participants, const std::vector<std::string>& observers = {});

  enum class Result { Ignored, Waiting, Complete };

  // A READY report before the start; Complete once all participants and observers are ready.
  Result ready(const std::string& participant);
  // An UPDATE (leaving = false) report for `tick`, or a LEAVING one (leaving = true): the
  // participant is out of the barrier, whatever `tick` says (the environment reports a dead
  // agent gone in the tick it finds out). UPDATEs for other ticks than the current one, and
  // reports from unknown or departed participants, are Ignored. Before the start a LEAVING
  // participant is no longer awaited for READY (Complete when everybody else is ready). Complete when the last
  // outstanding participant of the current tick reported or left; the barrier then moves to the
  // next tick.
  Result report(const std::string& participant, std::uint32_t tick, bool leaving);

  bool started() const { return started_; }
  std::uint32_t currentTick() const { return tick_; }
  // Start ticking (after READY and the initial plan); tick 0 becomes current.
  void start();
  const std::set<std::string>& participants() const { return participants_; }
  std::set<std::string> outstanding() const;

 private:
  std::set<std::string> participants_;
  std::set<std::string> observers_;
  std::set<std::string> observers_ready_;
  std::set<std::string> done_;
  bool started_ = false;
  std::uint32_t tick_ = 0;
};

}  // namespace glocal_clock
