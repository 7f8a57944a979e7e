// `cartrailer report DIR`: the figures and the interactive report of a run.
#include "cli/report_command.h"

#include <filesystem>
#include <iostream>
#include <optional>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/report/report.h"

namespace cartrailer::cli {

void AddReportCommand(CLI::App& app, std::function<int()>* run) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Write the SVG figures (fig_*.svg) and a self-contained report.html into a run directory "
                "made by plan or simulate");
  cmd->add_option("dir", *dir, "Run directory")->required();
  cmd->callback([dir, run] {
    *run = [dir] {
      // Under the folder's lock: a run publishing a new folder meanwhile
      // would leave figures of the old run beside the new one's files.
      // (Only on a folder that exists: a wrong DIR writes nothing.)
      std::optional<io::OutputLock> lock;
      if (std::filesystem::is_directory(*dir)) lock.emplace(std::filesystem::canonical(*dir).string());
      report::WriteReport(*dir);
      std::cout << "report: open " << *dir << "/report.html (figures: " << *dir << "/fig_*.svg)\n";
      return 0;
    };
  });
}

}  // namespace cartrailer::cli
