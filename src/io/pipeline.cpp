#include "io/pipeline.h"

#include "io/plan_io.h"
#include "plan/auto_plan.h"

namespace cartrailer::io {

ScenarioPlan PlanScenario(const Scenario& s, const PlanScenarioOptions& options) {
  ScenarioPlan out;
  AutoPlanOptions a;
  a.time_limit = options.time_limit > 0 ? options.time_limit : s.time_limit;
  if (HasGivenGuess(s)) {
    const Eigen::VectorXd given = InitialCoefficients(s);
    out.result = PlanAuto(s.problem, s.stages, &given, s.planner, a);
  } else {
    out.result = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  }
  out.check = CheckPlan(s, out.result);
  out.json = PlanJson(s, out.result, out.check);
  return out;
}

}  // namespace cartrailer::io
