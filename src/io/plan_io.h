#pragma once
// Output files of `cartrailer plan` (path.csv, coefficients.csv, plan.json)
// and the atomic writing that leaves nothing half-written.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plan/path_check.h"
#include "plan/planner.h"

namespace cartrailer::io {

struct Scenario;

// Collects files in memory and moves them into a directory all at once
// (write to DIR/.name.tmp, then rename), so an error leaves no partial set.
class OutputSet {
 public:
  void Add(const std::string& name, std::string contents);
  // Creates `dir` if needed and renames every file into place.
  void Commit(const std::string& dir) const;

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

// The whole of a text file (throws Error naming it when unreadable).
std::string ReadText(const std::string& path);

// path.csv: s,x,y,steer,heading0[,heading1...],u1,u2; lengths in the
// scenario's unit, angles in radians, u1 = dx/ds, u2 = dsteer/ds.
std::string PathCsv(const Scenario& scenario, const PlanResult& result);
// coefficients.csv: term,speed,steer_rate (normalized by the wheelbase).
std::string CoefficientsCsv(const PlanResult& result);
Eigen::VectorXd ReadCoefficientsCsv(const std::string& path, int num_terms);

// The exact check of a plan at its nodes and half-way points.
PathCheck CheckPlan(const Scenario& scenario, const PlanResult& result);
// Count of direction changes of the car along the path.
int CountCusps(const PlanResult& result);
// Arc length of the car's rear-axle midpoint along the path, in the
// problem's length unit (SI): the polyline through the nodes and the
// half-way points (2N chords; the path is smooth, so the chords' shortfall
// is O(1/N^2), far below the scenario's precision at N = 400).
double PathLength(const PlanResult& result);

nlohmann::json PlanJson(const Scenario& scenario, const PlanResult& result, const PathCheck& check);
std::string Summary(const Scenario& scenario, const PlanResult& result, const PathCheck& check);

}  // namespace cartrailer::io
