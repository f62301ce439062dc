// glocal_generate: write a seeded benchmark mission (the paper's setup) as mission YAML.
//   glocal_generate --name problem_1 --tasks 50 [--agents 10] [--capabilities 4]
//                   [--failure-margin 3] [--area 1000] [--seed 1] -o FILE.yaml
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "glocal_core/cli_args.h"
#include "glocal_core/instance_generator.h"
#include "glocal_core/mission_io.h"

namespace {
int usage(const std::string& problem) {
  std::cerr << "glocal_generate: " << problem << "\n"
            << "usage: glocal_generate --name NAME --tasks N [--agents M] [--capabilities K] "
               "[--failure-margin F] [--area METRES] [--seed S] [--return-to-start] -o FILE.yaml\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  glocal::InstanceSpec spec;
  std::string out;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
        return argv[++i];
      };
      if (flag == "--help" || flag == "-h") {
        std::cout << "usage: glocal_generate --name NAME --tasks N [--agents M] [--capabilities K] "
                     "[--failure-margin F] [--area METRES] [--seed S] [--return-to-start] -o FILE.yaml\n";
        return 0;
      }
      if (flag == "--name") spec.name = value();
      else if (flag == "--tasks") spec.tasks = static_cast<int>(glocal::integerArg(flag, value()));
      else if (flag == "--agents") spec.agents = static_cast<int>(glocal::integerArg(flag, value()));
      else if (flag == "--capabilities") spec.capabilities = static_cast<int>(glocal::integerArg(flag, value()));
      else if (flag == "--failure-margin") spec.failure_margin = static_cast<int>(glocal::integerArg(flag, value()));
      else if (flag == "--area") spec.area_m = glocal::realArg(flag, value());
      else if (flag == "--seed") spec.seed = static_cast<std::uint64_t>(glocal::integerArg(flag, value()));
      else if (flag == "--return-to-start") spec.return_to_start = true;
      else if (flag == "-o" || flag == "--output") out = value();
      else return usage("unknown argument '" + flag + "'");
    }
    if (out.empty()) return usage("-o FILE.yaml is required");
    const glocal::Mission mission = glocal::generateInstance(spec);
    glocal::saveMission(mission, out);
    std::cout << "glocal_generate: wrote " << out << " (" << mission.agents.size() << " agents, "
              << mission.tasks.size() << " tasks, " << mission.capabilities.size() << " capabilities, seed "
              << spec.seed << ")\n";
    return 0;
  } catch (const std::exception& e) {
    return usage(e.what());
  }
}
