// cartrailer: plan, time and track maneuvers of a car with 0, 1 or 2 trailers.
// Exit status: 0 success, 1 a numerical failure (did not converge; the best
// iterate is still written), 2 bad input (message on stderr, nothing written).
#include <CLI/CLI.hpp>
#include <iostream>

#include "io/plan_io.h"
#include "io/scenario.h"
#include "model/error.h"

namespace ct = cartrailer;

namespace {

int RunPlan(const std::string& scenario_file, const std::string& out_dir, bool json,
            const std::string& initial) {
  ct::io::Scenario s = ct::io::LoadScenario(scenario_file);
  if (!initial.empty()) s.initial_guess.coefficients_file = initial;
  const Eigen::VectorXd lambda0 = ct::io::InitialCoefficients(s);
  const ct::PlanResult r = ct::Plan(s.problem, s.stages, lambda0, s.planner);
  const ct::PathCheck c = ct::io::CheckPlan(s, r);
  const nlohmann::json j = ct::io::PlanJson(s, r, c);
  ct::io::OutputSet out;
  out.Add("scenario.yaml", ct::io::ReadText(scenario_file));
  out.Add("path.csv", ct::io::PathCsv(s, r));
  out.Add("coefficients.csv", ct::io::CoefficientsCsv(r));
  out.Add("plan.json", j.dump(2) + "\n");
  out.Commit(out_dir);
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << ct::io::Summary(s, r, c) << "\n";
  }
  return r.status == ct::PlanStatus::kConverged ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cartrailer: plan, time and track tight maneuvers of a car towing 0, 1 or 2 trailers"};
  app.require_subcommand(1);

  std::string scenario, out_dir, initial;
  bool json = false;
  CLI::App* plan = app.add_subcommand("plan", "Plan a path (paper section II) and write DIR/path.csv, "
                                              "DIR/coefficients.csv and DIR/plan.json");
  plan->add_option("scenario", scenario, "Scenario file (YAML)")->required();
  plan->add_option("-o,--output", out_dir, "Output directory")->required();
  plan->add_flag("--json", json, "Print plan.json to standard output instead of the summary");
  plan->add_option("--initial", initial, "Initial guess: a coefficients.csv from an earlier plan");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*plan) return RunPlan(scenario, out_dir, json, initial);
  } catch (const ct::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
