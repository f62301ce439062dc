#pragma once
// Members that each fire at a period of their own off one shared tick (glocal_ros::SharedTimers:
// one ROS timer per period for every agent of a process, docs/scale.md "Agents as nodelets").
// A member started at time s is due at s + period. A tick fires the members due by then or within
// a tenth of a period after it (kEarly: a member started with the shared timer itself is due a
// hair after its first tick) and moves each one's due time on by whole periods past the tick, so
// a late tick makes up no missed firing. With ticks every `period`, a started member fires once
// per tick from its first or second tick on.
#include <cstdint>
#include <map>
#include <vector>

namespace glocal {

class SharedSchedule {
 public:
  using Id = std::uint64_t;
  static constexpr double kEarly = 0.1;  // of a period
  // A period must be finite and > 0: std::invalid_argument otherwise.
  static void checkPeriod(double period_s);
  // Times in seconds of one monotonic clock; `period_s` as checkPeriod wants it.
  void add(Id id, double period_s, double now_s, bool started);
  void start(Id id, double now_s);  // due one period from now; a started member is left as it is
  void stop(Id id);
  void remove(Id id);
  bool started(Id id) const;
  bool anyStarted() const;
  // The members due at `now_s`, in id order, each moved on to its next due time.
  std::vector<Id> due(double now_s);

 private:
  struct Member {
    double period_s;
    double due_s;
    bool started;
  };
  std::map<Id, Member> members_;
};

}  // namespace glocal
