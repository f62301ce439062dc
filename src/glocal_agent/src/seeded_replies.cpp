#include "glocal_agent/seeded_replies.h"

#include <algorithm>
#include <cmath>

#include "glocal_core/rng.h"

namespace glocal_agent {

double seededReplyDelay_s(std::uint64_t seed, std::uint32_t tick, int task, const std::string& responder, double delay_s) {
  // FNV-1a over the responder's name, mixed with the rest through the RNG's splitmix64 seeding:
  // a fixed function on every platform (std::hash is not).
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : responder) h = (h ^ c) * 0x100000001b3ULL;
  glocal::Rng rng(seed ^ (h * 0x9E3779B97F4A7C15ULL) ^ (static_cast<std::uint64_t>(tick) << 32) ^
                  static_cast<std::uint64_t>(static_cast<std::uint32_t>(task)));
  return delay_s * rng.uniform();
}

std::vector<Reply> firstSeededReplies(const std::vector<Reply>& replies, std::uint64_t seed, std::uint32_t tick,
                                      int task, double delay_s, double check_s) {
  std::vector<std::pair<double, Reply>> arrivals;
  for (const Reply& r : replies) arrivals.emplace_back(seededReplyDelay_s(seed, tick, task, r.agent, delay_s), r);
  std::vector<Reply> found;
  if (arrivals.empty()) return found;
  std::sort(arrivals.begin(), arrivals.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first < b.first : a.second.agent < b.second.agent; });
  // The first check at k * check_s (k >= 1) with a reply in: k = ceil(earliest / check_s).
  const double k = std::max(1.0, std::ceil(arrivals.front().first / check_s));
  const double at = k * check_s;
  for (const auto& [delay, reply] : arrivals) {
    if (delay <= at) found.push_back(reply);
  }
  return found;
}

}  // namespace glocal_agent
