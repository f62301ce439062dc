#include "glocal_environment/session_journal.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace glocal_environment {

namespace {
const char* kMagic = "glocal-journal";
const char* kVersion = "1";

char kindLetter(JournalEntry::Kind k) {
  switch (k) {
    case JournalEntry::Kind::Report:
      return 'R';
    case JournalEntry::Kind::Plan:
      return 'P';
    case JournalEntry::Kind::TaskLock:
      return 'T';
    case JournalEntry::Kind::PlannerLock:
      return 'K';
    case JournalEntry::Kind::Left:
      return 'L';
    case JournalEntry::Kind::AbortReplan:
      return 'X';
    case JournalEntry::Kind::Close:
      return 'C';
    case JournalEntry::Kind::Announced:
      return 'N';
    case JournalEntry::Kind::RoundReported:
      return 'D';
    case JournalEntry::Kind::Blocked:
      return 'B';
    case JournalEntry::Kind::End:
      return 'E';
  }
  return '?';
}

std::string real(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);  // exact: the replayed state is bit-identical
  return buf;
}

void putList(std::ostringstream& out, const std::vector<int>& list) {
  out << ' ' << list.size();
  for (int v : list) out << ' ' << v;
}

// Reads the fields of one line in order; any shortfall or junk names the line.
class Fields {
 public:
  explicit Fields(const std::string& line) : line_(line), in_(line) {}
  std::string word() {
    std::string w;
    if (!(in_ >> w)) fail("too few fields");
    return w;
  }
  long long integer(long long lo, long long hi) {
    const std::string w = word();
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(w, &used);
    } catch (const std::exception&) {
      fail("'" + w + "' is not an integer");
    }
    if (used != w.size() || v < lo || v > hi)
      fail("'" + w + "' is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  double number() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size()) fail("'" + w + "' is not a number");
    return v;
  }
  std::vector<int> list() {
    const long long n = integer(0, 1 << 24);
    std::vector<int> out;
    for (long long i = 0; i < n; ++i) out.push_back(static_cast<int>(integer(-1, 1 << 30)));
    return out;
  }
  std::string rest() {
    std::string r;
    std::getline(in_ >> std::ws, r);
    return r;
  }
  void end() {
    std::string extra;
    if (in_ >> extra) fail("unexpected '" + extra + "'");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument("journal line '" + line_ + "': " + why);
  }

 private:
  const std::string& line_;
  std::istringstream in_;
};

constexpr long long kTickMax = 0xffffffffLL;
constexpr long long kIndexMax = 1 << 30;

FailureCause causeNamed(Fields& f) {
  const std::string w = f.word();
  for (FailureCause c : {FailureCause::Injected, FailureCause::Crash, FailureCause::Hang, FailureCause::Navigation}) {
    if (w == name(c)) return c;
  }
  f.fail("unknown cause '" + w + "'");
}
AgentReport reportFields(Fields& f) {
  AgentReport r;
  r.agent = static_cast<int>(f.integer(0, kIndexMax));
  r.tick = static_cast<std::uint32_t>(f.integer(0, kTickMax));
  r.position.x = f.number();
  r.position.y = f.number();
  r.mode = static_cast<std::uint8_t>(f.integer(0, 255));
  r.current_task = static_cast<int>(f.integer(-1, kIndexMax));
  r.work_done_s = f.number();
  r.allocated = f.list();
  r.completed_now = f.list();
  return r;
}
// E wall_time_s, or A wall_time_s why...
JournalEntry endFields(Fields& f, bool early) {
  JournalEntry e{JournalEntry::Kind::End};
  e.wall_time_s = f.number();
  if (early) e.why = f.rest();
  return e;
}
// T agent task 1|0, or B agent task tick.
JournalEntry taskLockFields(Fields& f, JournalEntry::Kind kind) {
  JournalEntry e{kind};
  e.agent = static_cast<int>(f.integer(0, kIndexMax));
  e.task = static_cast<int>(f.integer(0, kIndexMax));
  if (kind == JournalEntry::Kind::TaskLock) e.acquire = f.integer(0, 1) == 1;
  if (kind == JournalEntry::Kind::Blocked) e.tick = static_cast<std::uint32_t>(f.integer(0, kTickMax));
  return e;
}
JournalEntry roundReportedFields(Fields& f) {
  JournalEntry e{JournalEntry::Kind::RoundReported};
  e.agent = static_cast<int>(f.integer(0, kIndexMax));
  e.tick = static_cast<std::uint32_t>(f.integer(0, kTickMax));
  return e;
}
}  // namespace

std::string journalLine(const JournalEntry& e) {
  std::ostringstream out;
  out << (e.kind == JournalEntry::Kind::End && e.why ? 'A' : kindLetter(e.kind));
  switch (e.kind) {
    case JournalEntry::Kind::Report: {
      const AgentReport& r = e.report;
      out << ' ' << r.agent << ' ' << r.tick << ' ' << real(r.position.x) << ' ' << real(r.position.y) << ' '
          << static_cast<int>(r.mode) << ' ' << r.current_task << ' ' << real(r.work_done_s);
      putList(out, r.allocated);
      putList(out, r.completed_now);
      break;
    }
    case JournalEntry::Kind::Plan:
      out << ' ' << e.plan_id << ' ' << e.tick << ' ' << e.effective_tick;
      break;
    case JournalEntry::Kind::TaskLock:
      out << ' ' << e.agent << ' ' << e.task << ' ' << (e.acquire ? 1 : 0);
      break;
    case JournalEntry::Kind::PlannerLock:
      out << ' ' << e.agent << ' ' << (e.acquire ? 1 : 0);
      break;
    case JournalEntry::Kind::Left:
      out << ' ' << e.agent << ' ' << name(e.cause);
      break;
    case JournalEntry::Kind::AbortReplan:
      out << ' ' << e.tick;
      break;
    case JournalEntry::Kind::Close:
      break;
    case JournalEntry::Kind::Announced:
      out << ' ' << e.tick;
      putList(out, e.told);
      break;
    case JournalEntry::Kind::RoundReported:
      out << ' ' << e.agent << ' ' << e.tick;
      break;
    case JournalEntry::Kind::Blocked:
      out << ' ' << e.agent << ' ' << e.task << ' ' << e.tick;
      break;
    case JournalEntry::Kind::End:
      out << ' ' << real(e.wall_time_s);
      if (e.why) out << ' ' << *e.why;  // A: the rest of the line, possibly empty
      break;
  }
  return out.str();
}

JournalEntry parseJournalLine(const std::string& line) {
  Fields f(line);
  JournalEntry e;
  const std::string kind = f.word();
  if (kind.size() != 1) f.fail("unknown entry '" + kind + "'");
  switch (kind[0]) {
    case 'R':
      e.kind = JournalEntry::Kind::Report;
      e.report = reportFields(f);
      break;
    case 'P':
      e.kind = JournalEntry::Kind::Plan;
      e.plan_id = static_cast<std::uint64_t>(f.integer(0, std::numeric_limits<long long>::max()));
      e.tick = static_cast<std::uint32_t>(f.integer(0, kTickMax));
      e.effective_tick = static_cast<std::uint32_t>(f.integer(0, kTickMax));
      break;
    case 'T':
      e = taskLockFields(f, JournalEntry::Kind::TaskLock);
      break;
    case 'K':
      e.kind = JournalEntry::Kind::PlannerLock;
      e.agent = static_cast<int>(f.integer(0, kIndexMax));
      e.acquire = f.integer(0, 1) == 1;
      break;
    case 'L':
      e.kind = JournalEntry::Kind::Left;
      e.agent = static_cast<int>(f.integer(0, kIndexMax));
      e.cause = causeNamed(f);
      break;
    case 'X':
      e.kind = JournalEntry::Kind::AbortReplan;
      e.tick = static_cast<std::uint32_t>(f.integer(0, kTickMax));
      break;
    case 'C':
      e.kind = JournalEntry::Kind::Close;
      break;
    case 'N':
      e.kind = JournalEntry::Kind::Announced;
      e.tick = static_cast<std::uint32_t>(f.integer(0, kTickMax));
      e.told = f.list();
      break;
    case 'D':
      e = roundReportedFields(f);
      break;
    case 'B':
      e = taskLockFields(f, JournalEntry::Kind::Blocked);
      break;
    case 'E':
      e = endFields(f, /*early=*/false);
      break;
    case 'A':
      return endFields(f, /*early=*/true);  // why: the rest of the line
    default:
      f.fail("unknown entry '" + kind + "'");
  }
  f.end();
  return e;
}

JournalFile::JournalFile(const std::string& path, const std::string& launch_id, double now_s)
    : path_(path), started_s_(now_s) {
  const std::string prefix = std::string(kMagic) + " " + kVersion + " " + launch_id + " ";
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (in) text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // A line without its newline was cut by the kill: it was never taken (append() returned after it).
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    lines.push_back(text.substr(start, nl - start));
  }
  const bool ours = !lines.empty() && lines.front().compare(0, prefix.size(), prefix) == 0;
  if (ours) {
    previous_.assign(lines.begin() + 1, lines.end());
    started_s_ = std::strtod(lines.front().c_str() + prefix.size(), nullptr);
  }
  const std::string header = prefix + real(started_s_);
  // Rewritten whole (the header and the complete lines) to PATH.tmp and renamed, so a kill now
  // loses nothing; what follows is appended to it.
  const std::string tmp = path + ".tmp";
  std::FILE* out = std::fopen(tmp.c_str(), "w");
  bool ok = out != nullptr && std::fputs((header + "\n").c_str(), out) >= 0;
  for (const std::string& line : previous_) ok = ok && std::fputs((line + "\n").c_str(), out) >= 0;
  if (out) ok = std::fclose(out) == 0 && ok;
  ok = ok && std::rename(tmp.c_str(), path.c_str()) == 0;
  if (ok) file_ = std::fopen(path.c_str(), "a");
  if (!ok || !file_) throw std::runtime_error("journal " + path + ": cannot write: " + std::strerror(errno));
}

JournalFile::~JournalFile() {
  if (file_) std::fclose(file_);
}

bool JournalFile::append(const std::string& line) {
  if (!error_.empty()) return false;
  // One write per entry; a failed one (a full disk) breaks the journal for good, not silently.
  if (std::fputs((line + "\n").c_str(), file_) < 0 || std::fflush(file_) != 0) {
    error_ = "journal " + path_ + ": cannot write: " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace glocal_environment
