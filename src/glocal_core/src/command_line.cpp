#include "glocal_core/command_line.h"

#include <boost/program_options.hpp>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "glocal_core/cli_args.h"

namespace glocal {

namespace po = boost::program_options;

struct CommandLine::Impl {
  std::string program, usage, about, epilog;
  po::options_description options{"options", 100, 50};
  struct Positional {
    std::string name, what;
    std::string* out;
    bool optional;
  };
  std::vector<Positional> positionals;  // in command-line order
  // After parsing: what to do with each option's text (convert, range-check, store).
  std::vector<std::function<void(const po::variables_map&)>> store;
  bool help = false;
};

namespace {
// "output,o" -> "--output"
std::string longName(const std::string& name) { return "--" + name.substr(0, name.find(',')); }
std::string key(const std::string& name) { return name.substr(0, name.find(',')); }
}  // namespace

CommandLine::CommandLine(std::string program, std::string usage, std::string about) : impl_(std::make_unique<Impl>()) {
  impl_->program = std::move(program);
  impl_->usage = std::move(usage);
  impl_->about = std::move(about);
  impl_->options.add_options()("help,h", po::bool_switch(&impl_->help), "print this help and exit");
}

CommandLine::~CommandLine() = default;
CommandLine::CommandLine(CommandLine&&) noexcept = default;
CommandLine& CommandLine::operator=(CommandLine&&) noexcept = default;

CommandLine& CommandLine::text(const std::string& name, std::string* out, const std::string& help) {
  impl_->options.add_options()(name.c_str(), po::value<std::string>()->value_name("TEXT"), help.c_str());
  impl_->store.push_back([out, k = key(name)](const po::variables_map& vm) {
    if (vm.count(k)) *out = vm[k].as<std::string>();
  });
  return *this;
}

CommandLine& CommandLine::integer(const std::string& name, long long* out, const std::string& help, long long lo,
                                  long long hi, bool* given) {
  impl_->options.add_options()(name.c_str(), po::value<std::string>()->value_name("N"), help.c_str());
  impl_->store.push_back([=, k = key(name), flag = longName(name)](const po::variables_map& vm) {
    if (!vm.count(k)) return;
    const std::string text = vm[k].as<std::string>();
    const long long v = integerArg(flag, text);
    if (v < lo || v > hi) {
      throw std::invalid_argument(flag + " = '" + text + "': must be in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]");
    }
    *out = v;
    if (given) *given = true;
  });
  return *this;
}

CommandLine& CommandLine::real(const std::string& name, double* out, const std::string& help, bool* given) {
  impl_->options.add_options()(name.c_str(), po::value<std::string>()->value_name("X"), help.c_str());
  impl_->store.push_back([=, k = key(name), flag = longName(name)](const po::variables_map& vm) {
    if (!vm.count(k)) return;
    *out = realArg(flag, vm[k].as<std::string>());
    if (given) *given = true;
  });
  return *this;
}

CommandLine& CommandLine::flag(const std::string& name, bool* out, const std::string& help) {
  impl_->options.add_options()(name.c_str(), po::bool_switch(out), help.c_str());
  return *this;
}

CommandLine& CommandLine::positional(const std::string& name, std::string* out, const std::string& what,
                                     bool optional) {
  impl_->positionals.push_back({name, what, out, optional});
  return *this;
}

CommandLine& CommandLine::epilog(const std::string& text) {
  impl_->epilog = text;
  return *this;
}

std::string CommandLine::usageLine() const { return "usage: " + impl_->program + " " + impl_->usage; }

std::string CommandLine::help() const {
  std::ostringstream out;
  out << usageLine() << "\n" << impl_->about << "\n\n";
  for (const auto& p : impl_->positionals) out << "  " << p.name << "\n      the " << p.what << "\n";
  out << impl_->options;
  if (!impl_->epilog.empty()) out << "\n" << impl_->epilog << "\n";
  return out.str();
}

bool CommandLine::parse(int argc, const char* const* argv) {
  po::options_description all;
  all.add(impl_->options);
  po::positional_options_description positional;
  for (std::size_t i = 0; i < impl_->positionals.size(); ++i) {
    const std::string slot = "__positional_" + std::to_string(i);
    all.add_options()(slot.c_str(), po::value<std::string>());
    positional.add(slot.c_str(), 1);
  }
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::too_many_positional_options_error&) {
    const std::string what = impl_->positionals.empty() ? "argument" : impl_->positionals.back().what;
    throw std::invalid_argument((impl_->positionals.size() == 1 ? "one " + what + " only" : "too many arguments") +
                                " (an extra argument?)\n" + usageLine());
  } catch (const po::error& e) {
    throw std::invalid_argument(std::string(e.what()) + "\n" + usageLine());
  }
  if (impl_->help) {
    std::cout << help();
    return false;
  }
  for (const auto& store : impl_->store) store(vm);
  for (std::size_t i = 0; i < impl_->positionals.size(); ++i) {
    const auto& p = impl_->positionals[i];
    const std::string slot = "__positional_" + std::to_string(i);
    if (vm.count(slot))
      *p.out = vm[slot].as<std::string>();
    else if (!p.optional)
      throw std::invalid_argument("no " + p.what + " given\n" + usageLine());
  }
  return true;
}

}  // namespace glocal
