#include "io/pipeline.h"

#include "io/plan_io.h"
#include "plan/auto_plan.h"

namespace cartrailer::io {

ImproveResult ImproveScenarioPlan(const Scenario& s, const PlanResult& plan) {
  ImproveOptions options = s.improve;
  options.max_speed = s.trajectory.max_speed;
  options.max_steer_rate = s.trajectory.max_steer_rate;
  return ImprovePlan(s.problem, s.stages, s.planner, plan, options);
}

nlohmann::json ImproveJson(const ImproveResult& r, const ImproveOptions& options) {
  // Costs are in wheelbases (length, cusps_and_length) or seconds (time).
  return {{"name", ToString(options.objective)}, {"status", ToString(r.status)}, {"history", r.objective},
          {"trials", r.trials}, {"accepted", r.accepted}, {"wall_time_ms", r.wall_time_ms}};
}

ScenarioPlan PlanScenario(const Scenario& s, const PlanScenarioOptions& options) {
  ScenarioPlan out;
  AutoPlanOptions a;
  a.time_limit = options.time_limit > 0 ? options.time_limit : s.time_limit;
  a.fallback = s.fallback;
  PlanResult planned;
  if (HasGivenGuess(s)) {
    const Eigen::VectorXd given = InitialCoefficients(s);
    planned = PlanAuto(s.problem, s.stages, &given, s.planner, a);
  } else {
    planned = PlanAuto(s.problem, s.stages, nullptr, s.planner, a);
  }
  const ImproveResult improved = ImproveScenarioPlan(s, planned);
  out.result = improved.plan;
  // The automatic planner's record stays with the improved plan.
  out.result.attempts = planned.attempts;
  out.result.front_end = planned.front_end;
  out.result.message = planned.message;
  FillPathCentred(s.problem, s.planner, &out.result);
  out.check = CheckPlan(s, out.result);
  out.json = PlanJson(s, out.result, out.check);
  out.json["objective"] = ImproveJson(improved, s.improve);
  return out;
}

}  // namespace cartrailer::io
