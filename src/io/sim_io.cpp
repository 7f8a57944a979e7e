#include "cartrailer/io/sim_io.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cartrailer/control/tracking.h"
#include "cartrailer/io/plan_io.h"

namespace cartrailer::io {
namespace {

// Every file here is read back (by report); see ExactNumber.
std::string Num(double v) { return ExactNumber(v); }

// A state component in the scenario's units.
double Out(const Scenario& s, int i, double v) {
  return i == StateIndex::kX || i == StateIndex::kY ? v / s.units.length : v;
}

}  // namespace

std::string TrajectoryCsv(const Scenario& s, const Trajectory& tr) {
  std::ostringstream out;
  out << "t";
  for (const std::string& name : s.problem.vehicle.StateNames()) out << "," << name;
  out << ",u1,u2\n";
  for (int k = 0; k < tr.num_points(); ++k) {
    out << Num(tr.times[k]);
    for (int i = 0; i < tr.x_d.rows(); ++i) out << "," << Num(Out(s, i, tr.x_d(i, k)));
    out << "," << Num(tr.u_ff(InputIndex::kSpeed, k) / s.units.length) << ","
        << Num(tr.u_ff(InputIndex::kSteerRate, k)) << "\n";
  }
  return out.str();
}

std::string GainsCsv(const Scenario& s, const Trajectory& tr, const FiniteHorizonLqrResult& gains) {
  std::ostringstream out;
  const std::vector<std::string> names = s.problem.vehicle.StateNames();
  out << "t";
  for (const char* input : {"u1", "u2"}) {
    for (const std::string& name : names) out << ",k_" << input << "_" << name;
  }
  out << "\n";
  for (size_t k = 0; k < gains.K.size(); ++k) {
    out << Num(tr.times[static_cast<int>(k)]);
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < gains.K[k].cols(); ++c) out << "," << Num(gains.K[k](r, c));
    }
    out << "\n";
  }
  return out.str();
}

std::string LogCsv(const Scenario& s, const AutonomousLog& log) {
  std::ostringstream out;
  const std::vector<std::string> names = s.problem.vehicle.StateNames();
  out << "t";
  for (const std::string& name : names) out << "," << name << "_desired," << name << "_estimated," << name << "_true";
  out << ",drive_pwm,steer_pwm,drive_setpoint,steer_setpoint,u1,u2,enc_drive,enc_steer,enc_front_left,enc_front_right";
  for (int i = 1; i < static_cast<int>(names.size()) - 3; ++i) out << ",enc_jackknife" << i;
  out << "\n";
  const double L = s.units.length;
  for (int r = 0; r < log.rows(); ++r) {
    out << Num(log.t[r]);
    for (int i = 0; i < log.x_true.rows(); ++i) {
      out << "," << Num(Out(s, i, log.x_desired(i, r))) << "," << Num(Out(s, i, log.x_estimated(i, r))) << ","
          << Num(Out(s, i, log.x_true(i, r)));
    }
    out << "," << Num(log.commands(0, r)) << "," << Num(log.commands(1, r)) << "," << Num(log.commands(2, r) / L)
        << "," << Num(log.commands(3, r)) << "," << Num(log.commands(4, r) / L) << "," << Num(log.commands(5, r));
    for (int i = 0; i < log.counts.rows(); ++i) out << "," << log.counts(i, r);
    out << "\n";
  }
  return out.str();
}

SimulationSummary Summarize(const Scenario& s, const AutonomousLog& log) {
  SimulationSummary out;
  const int last = log.rows() - 1;
  for (int r = 0; r < log.rows(); ++r) {
    const Eigen::Vector2d e = log.x_true.col(r).head(2) - log.x_desired.col(r).head(2);
    out.max_position_error = std::max(out.max_position_error, e.norm());
    out.max_heading_error = std::max(
        out.max_heading_error,
        std::abs(WrapToPi(log.x_true(StateIndex::Heading(0), r) - log.x_desired(StateIndex::Heading(0), r))));
    for (int i = 1; i <= s.problem.vehicle.num_trailers(); ++i) {
      const double jt = Vehicle::Jackknife(log.x_true.col(r), i);
      const double jd = Vehicle::Jackknife(log.x_desired.col(r), i);
      out.max_jackknife_error = std::max(out.max_jackknife_error, std::abs(WrapToPi(jt - jd)));
    }
  }
  out.final_position_error = (log.x_true.col(last).head(2) - log.x_desired.col(last).head(2)).norm();
  out.final_estimate_error = (log.x_true.col(last).head(2) - log.x_estimated.col(last).head(2)).norm();
  out.clearance = CheckPath(s.problem, log.x_true);
  out.stop = ToString(log.runtime.stop);
  if (log.runtime.fault != DetectedFault::kNone) {
    out.fault = ToString(log.runtime.fault);
    out.fault_time = log.runtime.fault_time;
    out.fault_message = log.runtime.fault_message;
  }
  return out;
}

nlohmann::json SummaryJson(const Scenario& s, const SimulationSummary& m) {
  const double L = s.units.length;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["units"] = {{"length", s.units.length_name}, {"angle", "degree for *_deg, else radian"}};
  j["max_position_error"] = m.max_position_error / L;
  j["final_position_error"] = m.final_position_error / L;
  j["max_heading_error_deg"] = m.max_heading_error * 180 / M_PI;
  j["max_jackknife_error_deg"] = m.max_jackknife_error * 180 / M_PI;
  j["final_estimate_error"] = m.final_estimate_error / L;
  j["min_clearance"] = m.clearance.min_clearance / L;
  j["collided"] = m.clearance.collided;
  j["max_steer_excess_deg"] = m.clearance.steer_excess * 180 / M_PI;
  j["stop"] = m.stop;
  if (m.fault.empty()) {
    j["fault"] = nullptr;
  } else {
    j["fault"] = {{"kind", m.fault}, {"time_s", m.fault_time}, {"message", m.fault_message}};
  }
  return j;
}

}  // namespace cartrailer::io
