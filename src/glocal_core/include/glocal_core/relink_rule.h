#pragma once
// When a subscription's missing links must be negotiated again (docs/design.md §10, "links
// before tick 0").
//
// roscpp never retries a link whose negotiation failed: if the requestTopic call to a
// publisher's XML-RPC server fails (refused or reset, e.g. under load at start-up), the
// subscriber lacks that publisher for good, and a node waiting for the link before tick 0 waits
// until the stall watchdog ends the run. glocal_ros::LinkWatch then negotiates again with the
// publishers that have no link (a latched message comes with the new link). A link still being negotiated is not missing: the
// rule asks for the shortfall in two checks in a row, a check period apart.
#include <cstddef>

namespace glocal {

class RelinkRule {
 public:
  // One check: `linked` publisher links of the subscription, `registered` publishers the
  // master lists for its topic. True: negotiate the missing links again now (the rule starts over).
  bool check(std::size_t linked, std::size_t registered) {
    const bool short_now = linked < registered;
    const bool due = short_now && short_before_;
    short_before_ = short_now && !due;
    return due;
  }

 private:
  bool short_before_ = false;
};

// When a subscription that waits for a latched message (an agent's initial plan) must be made
// anew: its publisher links are all up, yet the message has not come, in `checks` checks in a
// row. A latched message comes with every new link, so a new subscription gets it; seen once in
// CI (one agent of ten never got plan 0 over a link that was up), cause unknown. The publisher
// may also still be computing it (the GA's plan 0): then a new subscription costs one link, and
// the message comes all the same.
class LatchedRule {
 public:
  explicit LatchedRule(int checks = 3) : checks_(checks) {}
  // One check: `received` the message is in; `linked` publisher links, `registered` publishers
  // the master lists. True: make the subscription anew now (the rule starts over).
  bool check(bool received, std::size_t linked, std::size_t registered) {
    const bool waiting = !received && linked >= 1 && linked >= registered;
    waited_ = waiting ? waited_ + 1 : 0;
    if (waited_ < checks_) return false;
    waited_ = 0;
    return true;
  }

 private:
  int checks_;
  int waited_ = 0;
};

}  // namespace glocal
