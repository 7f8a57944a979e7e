#include "io/pipeline.h"

#include "io/plan_io.h"

namespace cartrailer::io {

ScenarioPlan PlanScenario(const Scenario& s, const PlanScenarioOptions& /*options*/) {
  ScenarioPlan out;
  out.result = Plan(s.problem, s.stages, InitialCoefficients(s), s.planner);
  out.check = CheckPlan(s, out.result);
  out.json = PlanJson(s, out.result, out.check);
  return out;
}

}  // namespace cartrailer::io
