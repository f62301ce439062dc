// glocal_fuzz: a seeded mutation fuzzer for the bad-input paths (docs/testing.md, "Fuzzing".
//
//   glocal_fuzz TARGET CORPUS_DIR [--seconds S] [--seed N] [--work DIR] [--max-inputs K] [--keep-rejected R]
//   TARGET: mission (the mission YAML loader), tsplib (the TSPLIB reader), planner (the planner
//   parameter reader)
//
// Each input is a corpus file with 1..8 random edits (bit flips, byte inserts and deletes, block
// copies, splices from another corpus file, tokens that YAML and TSPLIB readers trip on). The
// loader must either accept it or reject it with the project's error (glocal::MissionError for
// missions and TSPLIB, std::invalid_argument for planner parameters) whose message names the
// input file — what the CLIs turn into a message and exit 2. Anything else is a finding: another
// exception type, a message that does not name the file, a crash (the input is in WORK/current
// before each call), or an input that takes longer than 10 s (a hang). Findings are written to
// WORK/finding-<n> with the reason; exit 1 when there are any, 0 otherwise, 2 on bad usage.
// --keep-rejected R keeps the first R cleanly rejected inputs as WORK/rejected-<k>, for a check
// that the command-line tools reject them with a message and exit 2 (test/scripts/test_fuzz.py).
// Same seed and corpus, same inputs (runs are bounded by --seconds and --max-inputs).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "glocal_core/command_line.h"
#include "glocal_core/mission_error.h"
#include "glocal_core/mission_io.h"
#include "glocal_core/tsplib.h"
#include "glocal_planner/ga_params.h"

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// Tokens the readers have to cope with: YAML structure and tags, numbers at and past the limits,
// TSPLIB keywords.
const std::vector<std::string> kTokens = {
    ": ", "- ", "[", "]", "{", "}", ",", "\n", "\t", "  ", "#", "&a ", "*a", "!!binary ", "!!map ", "~", "null",
    "''", "\"\\u0000\"", "-1", "0", "1e309", "-1e309", "nan", ".nan", ".inf", "-.inf", "4294967296", "99999999999999999999",
    "2147483648", "-0", "0x10", "true", "capability", "capabilities", "agents", "tasks", "position", "duration",
    "name", "v_max", "mission", "NODE_COORD_SECTION\n", "DIMENSION : ", "EOF\n", "EDGE_WEIGHT_TYPE : ", "EUC_2D",
    "population", "generations", "mutation_probability", "elitism", "tournament_size", "seed", "time_limit_s", "mode",
    "<<: *a", "? ", "|\n", ">\n", "---\n", "...\n", "%YAML 1.2\n"};

class Mutator {
 public:
  Mutator(std::uint64_t seed, std::vector<std::string> corpus) : rng_(seed), corpus_(std::move(corpus)) {}

  std::string next() {
    std::string s = corpus_[pick(corpus_.size())];
    const int edits = 1 + static_cast<int>(pick(8));
    for (int e = 0; e < edits; ++e) edit(s);
    return s;
  }

 private:
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

  void edit(std::string& s) {
    const std::size_t at = pick(s.size() + 1);
    switch (pick(7)) {
      case 0:  // flip a bit
        if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1 << pick(8));
        break;
      case 1:  // insert a random byte
        s.insert(at, 1, static_cast<char>(pick(256)));
        break;
      case 2: {  // delete a range
        if (s.empty()) break;
        const std::size_t from = pick(s.size());
        s.erase(from, 1 + pick(std::min<std::size_t>(32, s.size() - from)));
        break;
      }
      case 3: {  // copy a block elsewhere
        if (s.empty()) break;
        const std::size_t from = pick(s.size());
        const std::string block = s.substr(from, 1 + pick(64));
        s.insert(pick(s.size() + 1), block);
        break;
      }
      case 4: {  // splice a piece of another corpus file
        const std::string& other = corpus_[pick(corpus_.size())];
        if (other.empty()) break;
        const std::size_t from = pick(other.size());
        s.insert(at, other.substr(from, 1 + pick(128)));
        break;
      }
      case 5:  // a token the readers must cope with
        s.insert(at, kTokens[pick(kTokens.size())]);
        break;
      default: {  // replace a number-like run with a token
        const std::size_t digit = s.find_first_of("0123456789", at);
        if (digit == std::string::npos) break;
        const std::size_t end = s.find_first_not_of("0123456789.", digit);
        s.replace(digit, (end == std::string::npos ? s.size() : end) - digit, kTokens[pick(kTokens.size())]);
        break;
      }
    }
    if (s.size() > 1 << 16) s.resize(1 << 16);  // keep inputs small: this hunts bugs, not limits
  }

  std::mt19937_64 rng_;
  std::vector<std::string> corpus_;
};

// One call of the target's loader on `path`; "" when the input was handled (accepted — then
// `accepted` is set — or rejected the documented way), else what is wrong.
std::string judge(const std::string& target, const std::string& path, bool& accepted) {
  accepted = false;
  try {
    if (target == "mission") glocal::loadMission(path);
    else if (target == "tsplib") glocal::loadTsplib(path, 3);
    else glocal_planner::loadGaParams(path);
    accepted = true;
    return "";
  } catch (const glocal::MissionError& e) {
    if (target == "planner") return std::string("MissionError from the planner reader: ") + e.what();
    if (std::string(e.what()).find(path) == std::string::npos) return std::string("message without the file: ") + e.what();
    return "";
  } catch (const std::invalid_argument& e) {
    if (target != "planner") return std::string("std::invalid_argument instead of MissionError: ") + e.what();
    if (std::string(e.what()).find(path) == std::string::npos) return std::string("message without the file: ") + e.what();
    return "";
  } catch (const std::exception& e) {
    return std::string("unexpected exception: ") + e.what();
  } catch (...) {
    return "unexpected non-standard exception";
  }
}

struct Options {
  std::string target, corpus, work;
  double seconds = 10.0;
  long long seed = 1, max_inputs = -1, keep_rejected = 0;
};

// False when only --help was asked for; throws on a bad option.
bool parseOptions(int argc, char** argv, Options& o) {
  const long long most = std::numeric_limits<long long>::max();
  glocal::CommandLine cli(
      "glocal_fuzz", "mission|tsplib|planner CORPUS_DIR [options]",
      "A seeded mutation fuzzer of the suite's readers: every input must be read or refused with a\n"
      "clear error, never a crash or a hang.");
  cli.positional("TARGET", &o.target, "reader to fuzz: mission, tsplib or planner")
      .positional("CORPUS_DIR", &o.corpus, "corpus folder (seed inputs)")
      .real("seconds", &o.seconds, "how long to fuzz (default: 10)")
      .integer("seed", &o.seed, "the mutations' seed (default: 1)", 0, most)
      .integer("max-inputs", &o.max_inputs, "stop after this many inputs (default: no limit)", 1, most)
      .integer("keep-rejected", &o.keep_rejected, "keep this many refused inputs in the work folder (default: 0)", 0,
               most)
      .text("work", &o.work, "work folder (default: a temporary one)");
  if (!cli.parse(argc, argv)) return false;
  if (o.target != "mission" && o.target != "tsplib" && o.target != "planner") {
    throw std::invalid_argument("target = '" + o.target + "': must be mission, tsplib or planner\n" + cli.usageLine());
  }
  if (!(o.seconds > 0)) throw std::invalid_argument("--seconds = '" + std::to_string(o.seconds) + "': must be > 0");
  return true;
}

// Hang guard: an input that takes over 10 s is a finding, reported from this guard's thread.
class HangGuard {
 public:
  HangGuard(fs::path current, fs::path work) : current_(std::move(current)), work_(std::move(work)) {
    thread_ = std::thread([this] { watch(); });
  }
  ~HangGuard() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void started(long long input) {
    std::lock_guard<std::mutex> lock(mutex_);
    input_ = input;
    started_at_ = std::chrono::steady_clock::now();
  }
  void finished() {
    std::lock_guard<std::mutex> lock(mutex_);
    input_ = -1;
  }

 private:
  void watch() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done_) {
      cv_.wait_for(lock, std::chrono::milliseconds(200));
      if (input_ >= 0 && std::chrono::steady_clock::now() - started_at_ > std::chrono::seconds(10)) {
        fs::copy_file(current_, work_ / "finding-hang", fs::copy_options::overwrite_existing);
        std::cerr << "glocal_fuzz: input " << input_ << " hangs (over 10 s): " << (work_ / "finding-hang") << "\n";
        std::_Exit(1);
      }
    }
  }
  fs::path current_, work_;
  std::mutex mutex_;
  std::condition_variable cv_;
  long long input_ = -1;
  std::chrono::steady_clock::time_point started_at_;
  bool done_ = false;
  std::thread thread_;
};

struct Tally {
  long long inputs = 0, accepted = 0, findings = 0, kept = 0;
};

Tally fuzz(const Options& o, const std::vector<std::string>& corpus, const fs::path& work) {
  const fs::path current = work / "current";
  HangGuard guard(current, work);
  Mutator mutator(static_cast<std::uint64_t>(o.seed), corpus);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
  Tally t;
  while (std::chrono::steady_clock::now() < deadline && (o.max_inputs < 0 || t.inputs < o.max_inputs)) {
    const std::string input = mutator.next();
    writeFile(current, input);
    guard.started(t.inputs);
    bool ok = false;
    const std::string why = judge(o.target, current.string(), ok);
    t.accepted += ok;
    guard.finished();
    if (!why.empty()) {
      const fs::path finding = work / ("finding-" + std::to_string(t.findings++));
      writeFile(finding, input);
      writeFile(finding.string() + ".why", why + "\n");
      if (t.findings <= 5) std::cerr << "glocal_fuzz: finding " << finding << ": " << why << "\n";
    } else if (!ok && t.kept < o.keep_rejected) {
      writeFile(work / ("rejected-" + std::to_string(t.kept++)), input);
    }
    ++t.inputs;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    if (!parseOptions(argc, argv, o)) return 0;
  } catch (const std::exception& e) {
    std::cerr << "glocal_fuzz: " << e.what() << "\n";
    return 2;
  }
  const fs::path corpus_dir = o.corpus;
  const fs::path work = o.work.empty() ? fs::temp_directory_path() / ("glocal_fuzz_" + o.target) : fs::path(o.work);
  std::vector<std::string> corpus;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(corpus_dir, ec)) {
    if (entry.is_regular_file()) corpus.push_back(readFile(entry.path()));
  }
  if (ec || corpus.empty()) {
    std::cerr << "glocal_fuzz: corpus " << corpus_dir << ": " << (ec ? ec.message() : "no files") << "\n";
    return 2;
  }
  fs::create_directories(work, ec);
  const Tally t = fuzz(o, corpus, work);
  std::cout << "glocal_fuzz " << o.target << ": " << t.inputs << " inputs, " << t.accepted << " accepted, "
            << t.inputs - t.accepted - t.findings << " rejected cleanly, " << t.findings << " findings (seed " << o.seed
            << ", work " << work.string() << ")\n";
  return t.findings ? 1 : 0;
}
