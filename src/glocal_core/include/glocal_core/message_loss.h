#pragma once
// Seeded message loss (docs/faults.md, parameter message_loss): each receiving node drops the
// given fraction of the world_state, agent_state, help_request and willingness_reply messages it
// gets, as a lossy radio link would. The protocol copes by sending again what is not answered
// within resend_s. Thread-safe (callbacks of several threads may ask).
#include <cstdint>
#include <mutex>
#include <string>

#include "glocal_core/rng.h"

namespace glocal {

class MessageLoss {
 public:
  // `fraction` in [0, 1); `node` keeps the draws of different nodes of one run apart.
  MessageLoss(double fraction, std::uint64_t run_seed, std::uint64_t node)
      : fraction_(fraction), rng_(run_seed * 0x9E3779B97F4A7C15ULL + node * 0xD1B54A32D192ED03ULL + 1) {}

  bool enabled() const { return fraction_ > 0; }
  // True: drop this message.
  bool drop() {
    if (fraction_ <= 0) return false;
    std::lock_guard<std::mutex> lock(mutex_);
    const bool lost = rng_.chance(fraction_);
    dropped_ += lost;
    ++seen_;
    return lost;
  }
  std::uint64_t seen() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return seen_;
  }
  std::uint64_t dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
  }
  // "message loss dropped D of N <what>", for the end of a run's log.
  std::string summary(const std::string& what) const {
    return "message loss dropped " + std::to_string(dropped()) + " of " + std::to_string(seen()) + " " + what;
  }

 private:
  double fraction_;
  mutable std::mutex mutex_;
  Rng rng_;
  std::uint64_t dropped_ = 0;
  std::uint64_t seen_ = 0;
};

}  // namespace glocal
