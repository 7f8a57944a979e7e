// cartrailer: plan, time and track maneuvers of a car with zero, one or more off-axle trailers.
// Exit status: 0 success, 1 a numerical failure (did not converge; the best
// iterate is still written), 2 bad input (message on stderr, nothing written),
// 3 an internal error: an exception that bad input cannot explain (out of
// memory, a broken invariant) reached the top; "internal error: <what>" is
// printed and nothing is written. No exception escapes main (an escaped one
// would abort with 134 and no message).
#include <CLI/CLI.hpp>
#include <yaml-cpp/exceptions.h>
#include <cstdio>
#include <iostream>

#include <chrono>
#include <filesystem>
#include <optional>

#include "cartrailer/control/tracking.h"
#include "cli/generate_command.h"
#include "cli/modes.h"
#include "cli/report_command.h"
#include "cartrailer/io/limits.h"
#include "cartrailer/io/pipeline.h"
#include "cartrailer/plan/auto_plan.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/io/sim_io.h"
#include "cartrailer/model/error.h"
#include "cartrailer/sim/autonomous.h"
#include "cartrailer/sim/calibration_mode.h"
#include "cartrailer/trajectory/trajectory.h"

namespace ct = cartrailer;

namespace {

int RunPlan(const std::string& scenario_file, const std::string& out_dir, bool json,
            const std::string& initial, double time_limit, std::size_t max_memory) {
  ct::io::Scenario s = ct::io::LoadScenario(scenario_file);
  ct::io::RequireRunFolder(out_dir);  // before the work, not after it
  // A path on the command line is the shell's, relative to the working
  // directory (the scenario's own initial_guess.coefficients is relative to
  // the scenario's folder).
  if (!initial.empty()) s.initial_guess.coefficients_file = std::filesystem::absolute(initial).string();
  ct::io::CheckPlanMemory(s, max_memory);
  ct::io::PlanScenarioOptions options;
  options.time_limit = time_limit;
  const ct::io::ScenarioPlan sp = ct::io::PlanScenario(s, options);
  for (const std::string& w : sp.warnings) std::cerr << "warning: " << s.file << ": " << w << "\n";
  const ct::PlanResult& r = sp.result;
  const ct::PathCheck& c = sp.check;
  const nlohmann::json& j = sp.json;
  ct::io::OutputSet out;
  out.Add("scenario.yaml", ct::io::ReadText(scenario_file));
  out.Add("path.csv", ct::io::PathCsv(s, r));
  out.Add("coefficients.csv", ct::io::CoefficientsCsv(r));
  out.Add("plan.json", j.dump(2) + "\n");
  {
    // The whole folder is replaced, so a plan that did not converge leaves
    // nothing of an earlier run beside it.
    const ct::io::OutputLock lock(out_dir);
    out.Publish(out_dir);
  }
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << ct::io::Summary(s, r, c) << "\n";
  }
  return r.status == ct::PlanStatus::kConverged ? 0 : 1;
}

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Plans, or reuses DIR's converged plan of the same scenario text.
ct::PlanResult PlanOrReuse(const ct::io::Scenario& s, const std::string& scenario_text,
                           const std::string& out_dir, bool* reused) {
  namespace fs = std::filesystem;
  *reused = false;
  const fs::path dir(out_dir);
  // Read the earlier run under the folder's lock, so its files all come from
  // one run (another run may be publishing); plan without holding it.
  std::optional<Eigen::VectorXd> earlier;
  ct::PathOrigin earlier_origin = ct::PathOrigin::kStart;
  {
    const ct::io::OutputLock lock(out_dir);
    if (fs::exists(dir / "plan.json") && fs::exists(dir / "coefficients.csv") && fs::exists(dir / "scenario.yaml")) {
      try {
        if (ct::io::ReadText((dir / "scenario.yaml").string()) == scenario_text) {
          const nlohmann::json j = nlohmann::json::parse(ct::io::ReadText((dir / "plan.json").string()));
          if (j.value("status", "") == "converged") {
            earlier = ct::io::ReadCoefficientsCsv((dir / "coefficients.csv").string(), s.planner.num_terms);
            if (j.value("integrated_from", "start") == "goal") earlier_origin = ct::PathOrigin::kGoal;
          }
        }
      } catch (const std::exception&) {
        // An unreadable earlier run is simply planned again.
      }
    }
  }
  if (earlier) {
    // The automatic planner with only this start: the same frame and path
    // as the run that wrote it.
    ct::AutoPlanOptions only_given;
    only_given.front_end_levels.clear();
    only_given.named_guesses = false;
    only_given.time_limit = s.time_limit;
    only_given.given_origin = earlier_origin;
    ct::PlanResult r = ct::PlanAuto(s.problem, s.stages, &*earlier, s.planner, only_given);
    if (r.status == ct::PlanStatus::kConverged) {
      *reused = true;
      return r;
    }
  }
  const ct::io::ScenarioPlan sp = ct::io::PlanScenario(s);  // planned and improved
  for (const std::string& w : sp.warnings) std::cerr << "warning: " << s.file << ": " << w << "\n";
  return sp.result;
}

int RunSimulate(const std::string& scenario_file, const std::string& out_dir, const std::string& profile_name,
                unsigned seed, bool json, bool realtime, const std::string& calibration_file,
                std::size_t max_memory, const std::string& fault_text) {
  const auto t_all = std::chrono::steady_clock::now();
  const ct::FaultSpec fault = fault_text.empty() ? ct::FaultSpec{} : ct::ParseFaultSpec(fault_text);
  const ct::io::Scenario s = ct::io::LoadScenario(scenario_file);
  ct::io::RequireRunFolder(out_dir);  // before the work, not after it
  ct::io::CheckPlanMemory(s, max_memory);
  const ct::SimProfile profile = ct::ProfileByName(profile_name);
  const std::string scenario_text = ct::io::ReadText(scenario_file);

  auto t0 = std::chrono::steady_clock::now();
  bool reused = false;
  ct::io::SimulateScenarioOptions options;
  options.profile = profile_name;
  options.seed = seed;
  options.max_memory = max_memory;
  options.plan = PlanOrReuse(s, scenario_text, out_dir, &reused);
  const double plan_ms = MsSince(t0);
  if (realtime) options.autonomous.runtime.clock = ct::ClockMode::kWallClock;  // a key on stdin is an e-stop
  options.calibration_file = calibration_file;
  options.autonomous.fault = fault;
  const ct::io::SimulationResult r = ct::io::SimulateScenario(s, options);
  const ct::PlanResult& plan = r.plan;
  const ct::PathCheck& plan_check = r.plan_check;
  if (r.status == ct::io::SimulationStatus::kPlanNotConverged) {
    ct::io::OutputSet out;
    out.Add("scenario.yaml", scenario_text);
    out.Add("path.csv", ct::io::PathCsv(s, plan));
    out.Add("coefficients.csv", ct::io::CoefficientsCsv(plan));
    out.Add("plan.json", ct::io::PlanJson(s, plan, plan_check).dump(2) + "\n");
    {
      const ct::io::OutputLock lock(out_dir);
      out.Publish(out_dir);  // the folder holds exactly this run's files
    }
    std::cerr << "simulate: the plan did not converge (" << ct::ToString(plan.status)
              << "); its best iterate is in " << out_dir << "; nothing was driven\n";
    return 1;
  }
  if (r.status == ct::io::SimulationStatus::kGainsFailed) {
    std::cerr << "simulate: the LQR recursion broke down at set point " << r.gains.failed_step
              << "; check the tracking weights\n";
    return 1;
  }
  const ct::Trajectory& trajectory = r.trajectory;
  const ct::FiniteHorizonLqrResult& gains = r.gains;
  const ct::AutonomousLog& log = r.log;
  const ct::io::SimulationSummary& summary = r.summary;
  const double simulate_ms = r.simulate_ms;
  if (realtime) std::cerr << ct::FormatRuntimeReport(log.runtime, options.autonomous.lower.period) << "\n";

  nlohmann::json j = r.summary_json;
  j["plan_reused"] = reused;
  j["injected_fault"] = fault.active() ? nlohmann::json(fault_text) : nlohmann::json(nullptr);
  j["wall_time_ms"]["plan"] = plan_ms;
  j["wall_time_ms"]["total"] = MsSince(t_all);
  ct::io::OutputSet out;
  out.Add("scenario.yaml", scenario_text);
  out.Add("path.csv", ct::io::PathCsv(s, plan));
  out.Add("coefficients.csv", ct::io::CoefficientsCsv(plan));
  out.Add("plan.json", ct::io::PlanJson(s, plan, plan_check).dump(2) + "\n");
  out.Add("trajectory.csv", ct::io::TrajectoryCsv(s, trajectory));
  out.Add("gains.csv", ct::io::GainsCsv(s, trajectory, gains));
  out.Add("log.csv", ct::io::LogCsv(s, log));
  out.Add("summary.json", j.dump(2) + "\n");
  if (!profile.ideal_actuators) {
    // The calibration function of the car (paper Fig. 5), for the report.
    ct::SteeringGeometry geometry;
    geometry.wheelbase = s.problem.vehicle.params().wheelbase;
    std::string csv = "steer_deg,ratio\n";
    for (const ct::SteeringRatioSample& p : ct::SampleSteeringRatio(geometry)) {
      csv += ct::io::ExactNumber(p.x3 * 180 / M_PI) + "," + ct::io::ExactNumber(p.ratio) + "\n";
    }
    out.Add("calibration.csv", csv);
  }
  {
    const ct::io::OutputLock lock(out_dir);
    out.Publish(out_dir);
  }
  const double L = s.units.length;
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    // (without a room or obstacles there is nothing to clear: the check's
    // clearance is then its "infinite" 1e300)
    char clearance[96] = "no room or obstacles to clear";
    if (s.problem.room || !s.problem.obstacles.empty()) {
      std::snprintf(clearance, sizeof clearance, "min clearance %.2f %s", summary.clearance.min_clearance / L,
                    s.units.length_name.c_str());
    }
    std::printf("%s (%s): %s; max position error %.3f %s, final %.3f %s, max heading error %.2f deg, "
                "%s, %.1f s driven in %.0f ms\n",
                s.name.c_str(), profile.name.c_str(), summary.clearance.collided ? "COLLIDED" : "no collision",
                summary.max_position_error / L, s.units.length_name.c_str(), summary.final_position_error / L,
                s.units.length_name.c_str(), summary.max_heading_error * 180 / M_PI, clearance, trajectory.duration,
                simulate_ms);
  }
  if (log.runtime.stop == ct::StopReason::kFault) {
    std::fprintf(stderr, "simulate: fault at t = %.3f s: %s; the car was brought to a controlled stop\n",
                 log.runtime.fault_time, log.runtime.fault_message.c_str());
  }
  return summary.clearance.collided || log.runtime.stop == ct::StopReason::kFault ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cartrailer: plan, time and track tight maneuvers of a car towing zero, one or more off-axle trailers"};
  app.require_subcommand(1);

  std::string scenario, out_dir, initial;
  bool json = false;
  CLI::App* plan = app.add_subcommand("plan", "Plan a path (paper section II) and write DIR/path.csv, "
                                              "DIR/coefficients.csv and DIR/plan.json");
  plan->add_option("scenario", scenario, "Scenario file (YAML)")->required();
  plan->add_option("-o,--output", out_dir, "Output directory")->required();
  plan->add_flag("--json", json, "Print plan.json to standard output instead of the summary");
  plan->add_option("--initial", initial, "Initial guess: a coefficients.csv from an earlier plan");
  double time_limit = 0;
  plan->add_option("--time-limit", time_limit,
                   "Bound on the whole search in seconds (overrides planner.time_limit; default 10)")
      ->check(ct::cli::Seconds(/*zero_means_scenario=*/false));
  std::string max_memory = "2G";
  const char* max_memory_help =
      "Refuse (exit 2) a scenario whose estimated memory is above this, e.g. 512M or 8G (default 2G)";
  plan->add_option("--max-memory", max_memory, max_memory_help);

  std::string profile = "nominal";
  unsigned seed = 1;
  CLI::App* simulate = app.add_subcommand(
      "simulate", "Plan (or reuse DIR's plan), generate the trajectory and LQR gains, and drive the simulated "
                  "CATmobile in closed loop; writes trajectory.csv, gains.csv, log.csv and summary.json");
  simulate->add_option("scenario", scenario, "Scenario file (YAML)")->required();
  simulate->add_option("-o,--output", out_dir, "Output directory")->required();
  simulate->add_option("--profile", profile, "Simulator profile: nominal or realistic")
      ->check(CLI::IsMember({"nominal", "realistic"}));
  simulate->add_option("--seed", seed, "Seed of the simulator's random slip");
  simulate->add_flag("--json", json, "Print summary.json to standard output instead of the summary");
  simulate->add_option("--max-memory", max_memory, max_memory_help);
  bool realtime = false;
  std::string calibration_file;
  simulate->add_option("--calibration", calibration_file,
                       "Use this calibration.json (from `calibrate -o DIR`) instead of running the calibration drive");
  simulate->add_flag("--realtime", realtime,
                     "Drive in wall-clock time, the lower level on its own 5 ms thread; a key (or a line) on "
                     "standard input is an emergency stop");
  std::string fault_text;
  simulate->add_option("--fault", fault_text,
                       "Inject a fault KIND[@TIME s] on the vehicle (e.g. steer_stuck@20): encoder_dropout, "
                       "encoder_stuck, steer_stuck, drive_saturated, drive_dead, setpoint_late; exit 1 when a "
                       "detected fault stopped the car");

  std::function<int()> run_command;
  ct::cli::AddReportCommand(app, &run_command);
  ct::cli::AddModeCommands(app, &run_command);
  ct::cli::AddGenerateCommand(app, &run_command);
  ct::cli::AddBenchmarkCommand(app, &run_command);

  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return app.exit(e) == 0 ? 0 : 2;
    }
    if (run_command) return run_command();
    if (*plan) {
      return RunPlan(scenario, out_dir, json, initial, time_limit, ct::io::ParseByteSize(max_memory, "--max-memory"));
    }
    if (*simulate) {
      return RunSimulate(scenario, out_dir, profile, seed, json, realtime, calibration_file,
                         ct::io::ParseByteSize(max_memory, "--max-memory"), fault_text);
    }
  } catch (const ct::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const YAML::Exception& e) {
    // The loader turns YAML's errors into ct::Error with file:line; one that
    // still gets here comes from the input all the same.
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const nlohmann::json::parse_error& e) {
    std::cerr << "error: a JSON input file is not valid JSON: " << e.what() << "\n";
    return 2;
  } catch (const CLI::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << " (this is a bug or the machine ran out of resources; "
              << "please report it with the command line)\n";
    return 3;
  } catch (...) {
    std::cerr << "internal error: an unknown exception (a bug; please report it with the command line)\n";
    return 3;
  }
  return 2;
}
