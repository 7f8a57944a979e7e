// `cartrailer report DIR`: the figures and the interactive report of a run.
#include "cli/report_command.h"

#include <iostream>

#include "report/report.h"

namespace cartrailer::cli {

void AddReportCommand(CLI::App& app, std::function<int()>* run) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Write the SVG figures (fig_*.svg) and a self-contained report.html into a run directory "
                "made by plan or simulate");
  cmd->add_option("dir", *dir, "Run directory")->required();
  cmd->callback([dir, run] {
    *run = [dir] {
      report::WriteReport(*dir);
      std::cout << "report: open " << *dir << "/report.html (figures: " << *dir << "/fig_*.svg)\n";
      return 0;
    };
  });
}

}  // namespace cartrailer::cli
