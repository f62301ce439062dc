#include "glocal_clock/tick_barrier.h"

#include <algorithm>
#include <stdexcept>

namespace glocal_clock {

TickBarrier::TickBarrier(const std::vector<std::string>& participants, const std::vector<std::string>& observers)
    : participants_(participants.begin(), participants.end()), observers_(observers.begin(), observers.end()) {
  if (participants_.empty()) throw std::invalid_argument("tick barrier needs at least one participant");
  if (participants_.size() != participants.size()) throw std::invalid_argument("duplicate barrier participant");
  if (observers_.size() != observers.size()) throw std::invalid_argument("duplicate barrier observer");
  for (const auto& o : observers_) {
    if (participants_.count(o)) throw std::invalid_argument("observer '" + o + "' is a participant");
  }
}

TickBarrier::Result TickBarrier::ready(const std::string& participant) {
  if (started_) return Result::Ignored;
  if (participants_.count(participant)) done_.insert(participant);
  else if (observers_.count(participant)) observers_ready_.insert(participant);
  else return Result::Ignored;
  const bool all = std::includes(done_.begin(), done_.end(), participants_.begin(), participants_.end()) &&
                   observers_ready_.size() == observers_.size();
  return all ? Result::Complete : Result::Waiting;
}

void TickBarrier::start() {
  started_ = true;
  tick_ = 0;
  done_.clear();
}

TickBarrier::Result TickBarrier::report(const std::string& participant, std::uint32_t tick, bool leaving) {
  if (!participants_.count(participant)) return Result::Ignored;
  if (!started_) {
    // Dead before tick 0: tick 0 no longer waits for its READY.
    if (!leaving) return Result::Ignored;
    participants_.erase(participant);
    done_.erase(participant);
    const bool all = std::includes(done_.begin(), done_.end(), participants_.begin(), participants_.end()) &&
                     observers_ready_.size() == observers_.size();
    return all ? Result::Complete : Result::Waiting;
  }
  if (leaving) {
    // Whatever tick it is in: a participant that dies is reported gone by the environment,
    // possibly after it already reported the current tick, or while the clock waits for it.
    participants_.erase(participant);
    done_.erase(participant);
  } else {
    if (tick != tick_ || done_.count(participant)) return Result::Ignored;
    done_.insert(participant);
  }
  if (!std::includes(done_.begin(), done_.end(), participants_.begin(), participants_.end())) return Result::Waiting;
  done_.clear();
  ++tick_;
  return Result::Complete;
}

std::set<std::string> TickBarrier::outstanding() const {
  std::set<std::string> out;
  for (const auto& p : participants_) {
    if (!done_.count(p)) out.insert(p);
  }
  if (!started_) {
    for (const auto& o : observers_) {
      if (!observers_ready_.count(o)) out.insert(o);
    }
  }
  return out;
}

}  // namespace glocal_clock
