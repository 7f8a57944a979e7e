// `cartrailer generate`: a benchmark family feasible by construction
// (../../docs/benchmark.md).
#include "cli/generate_command.h"

#include <iostream>
#include <memory>

#include "cartrailer/io/generate.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"

namespace cartrailer::cli {

void AddGenerateCommand(CLI::App& app, std::function<int()>* run) {
  struct Args {
    std::string family, dir;
    int count = 1;
    std::uint64_t seed = 1;
    bool witness = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "generate", "Write COUNT scenarios of FAMILY, each feasible by construction, as DIR/<family>_<index>.yaml");
  cmd->add_option("family", a->family,
                  "parallel_park, dock, corridor, parking_lot, cluttered, mixed, open or street")
      ->required()
      ->check(CLI::IsMember(io::GeneratorFamilies()));
  cmd->add_option("--count", a->count, "Number of scenarios (>= 1)")->required();
  cmd->add_option("--seed", a->seed, "Seed: the same family, count and seed give the same files");
  cmd->add_option("-o,--output", a->dir, "Output directory")->required();
  cmd->add_flag("--witness", a->witness,
                "Also write each instance's witness path as DIR/<name>.witness.csv (for tests and debugging)");
  cmd->callback([a, run] {
    *run = [a] {
      if (a->count < 1) {
        throw Error("generate: --count = " + std::to_string(a->count) + " must be >= 1");
      }
      // Everything is made before anything is written: nothing half-written.
      io::OutputSet out;
      for (int i = 0; i < a->count; ++i) {
        const io::GeneratedScenario g = io::GenerateScenario(a->family, i, a->seed);
        out.Add(g.name + ".yaml", g.yaml);
        if (a->witness) out.Add(g.name + ".witness.csv", io::WitnessCsv(g));
      }
      out.Commit(a->dir);
      std::cout << "generate: wrote " << a->count << " " << a->family << " scenario(s) to " << a->dir << "\n";
      return 0;
    };
  });
}

}  // namespace cartrailer::cli
