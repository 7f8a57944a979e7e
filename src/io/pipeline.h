#pragma once
// The library's pipeline entry points over a loaded scenario: what the CLI's
// subcommands do, without files. Loading and writing files stays in io's
// other headers.
#include <nlohmann/json.hpp>

#include "io/scenario.h"
#include "plan/path_check.h"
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

// Plans `scenario` as `cartrailer plan` does.
ScenarioPlan PlanScenario(const Scenario& scenario, const PlanScenarioOptions& options = {});

}  // namespace cartrailer::io
