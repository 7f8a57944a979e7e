#pragma once
// The library's pipeline entry points over a loaded scenario: what the CLI's
// subcommands do, without files. Loading and writing files stays in io's
// other headers.
#include <nlohmann/json.hpp>

#include "io/scenario.h"
#include "plan/path_check.h"
#include "plan/improve.h"
#include "plan/planner.h"

namespace cartrailer::io {

struct PlanScenarioOptions {
  // Bounds the whole search (front end and every start) in seconds; <= 0
  // takes the scenario's planner.time_limit.
  double time_limit = 0.0;
};

struct ScenarioPlan {
  PlanResult result;   // the plan (or the best iterate, when not converged)
  PathCheck check;     // the exact check at nodes and half-way points
  nlohmann::json json;  // plan.json
  bool converged() const { return result.status == PlanStatus::kConverged; }
};

// The scenario's path improvement (planner: objective, ...) of a plan,
// measured against the scenario's trajectory limits (objective time).
ImproveResult ImproveScenarioPlan(const Scenario& scenario, const PlanResult& plan);
// plan.json's "objective": name, status, cost history, trials, accepted.
nlohmann::json ImproveJson(const ImproveResult& improved, const ImproveOptions& options);

// Plans `scenario` as `cartrailer plan` does (Plan, then ImprovePlan).
ScenarioPlan PlanScenario(const Scenario& scenario, const PlanScenarioOptions& options = {});

}  // namespace cartrailer::io
