#pragma once
// Output files of `cartrailer simulate`: trajectory.csv, gains.csv, log.csv
// and summary.json.
#include <nlohmann/json.hpp>
#include <string>

#include "cartrailer/control/lqr.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/plan/path_check.h"
#include "cartrailer/sim/autonomous.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer::io {

// trajectory.csv: t,<state names>,u1,u2 (desired state and feedforward;
// lengths in the scenario's unit, angles in radians, u1 in unit/s).
std::string TrajectoryCsv(const Scenario& s, const Trajectory& trajectory);
// gains.csv: t, then K row by row: k_<input>_<state> (SI gains: u in m/s
// and rad/s per m or rad of error).
std::string GainsCsv(const Scenario& s, const Trajectory& trajectory, const FiniteHorizonLqrResult& gains);
// log.csv: t, then <name>_desired,<name>_estimated,<name>_true per state
// component, then the commands and encoder counts.
std::string LogCsv(const Scenario& s, const AutonomousLog& log);

struct SimulationSummary {
  double max_position_error = 0;    // m, true rear axle vs desired
  double final_position_error = 0;  // m
  double max_heading_error = 0;     // rad, car heading
  double max_jackknife_error = 0;   // rad
  double final_estimate_error = 0;  // m, dead reckoning vs truth at the end
  PathCheck clearance;              // true footprints, exact geometry
  // How the run ended: "none" (the trajectory was driven to its end),
  // "emergency stop", "quit" or "fault"; and, after a fault, what the
  // vehicle software detected, when (s) and why.
  std::string stop = "none";
  std::string fault;                // DetectedFault name, "" when none
  double fault_time = 0;            // s
  std::string fault_message;
};
SimulationSummary Summarize(const Scenario& s, const AutonomousLog& log);

// ... with "stop", and "fault" (null, or {kind, time_s, message}).
nlohmann::json SummaryJson(const Scenario& s, const SimulationSummary& summary);

}  // namespace cartrailer::io
