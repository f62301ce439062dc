#pragma once
// The command lines of the suite's tools (glocal_sim, glocal_plan, glocal_check, glocal_generate,
// glocal_fuzz): one option table (Boost.Program_options) that parses the arguments and writes the
// --help text, so the two cannot disagree. Every value is read as text and converted here, so a
// bad one is named as typed: "--seed expects an integer, got 'x'", "--agents = '0': must be in
// [1, 100000]". An unknown option, a missing value or an extra positional argument is an error
// too (std::invalid_argument), never ignored.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glocal {

class CommandLine {
 public:
  // usage: the synopsis line(s) after "usage: "; about: what the command does (printed under it).
  CommandLine(std::string program, std::string usage, std::string about);
  ~CommandLine();
  CommandLine(CommandLine&&) noexcept;
  CommandLine& operator=(CommandLine&&) noexcept;

  // --name VALUE (name may be "output,o" for a short alias -o). help names the default, if any.
  CommandLine& text(const std::string& name, std::string* out, const std::string& help);
  // An integer in [lo, hi]; `given` (optional) is set when the option was on the command line.
  CommandLine& integer(const std::string& name, long long* out, const std::string& help, long long lo, long long hi,
                       bool* given = nullptr);
  CommandLine& real(const std::string& name, double* out, const std::string& help, bool* given = nullptr);
  // --name without a value.
  CommandLine& flag(const std::string& name, bool* out, const std::string& help);
  // The next positional argument, in order; required unless `optional`. `what` names it in help
  // and errors ("no mission file given").
  CommandLine& positional(const std::string& name, std::string* out, const std::string& what, bool optional = false);
  // Free text under the options in --help (defaults, exit codes).
  CommandLine& epilog(const std::string& text);

  // false: --help/-h was given and the help is written to stdout (exit 0). Throws
  // std::invalid_argument naming the option and value otherwise.
  bool parse(int argc, const char* const* argv);
  std::string help() const;
  std::string usageLine() const;  // "usage: ..." (for error messages)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glocal
