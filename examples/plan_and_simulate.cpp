// Plans a scenario and drives it on the simulated CATmobile through the
// library API (io/pipeline.h), without the cartrailer program or any file
// written:  plan_and_simulate SCENARIO.yaml [nominal|realistic]
// Exit status: 0 driven without collision, 1 a numerical failure or a
// collision, 2 bad input.
#include <cartrailer/io/pipeline.h>
#include <cartrailer/io/scenario.h>
#include <cartrailer/model/error.h>

#include <cmath>
#include <cstdio>

namespace ct = cartrailer;

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml [nominal|realistic]\n", argv[0]);
    return 2;
  }
  try {
    const ct::io::Scenario s = ct::io::LoadScenario(argv[1]);
    const ct::io::ScenarioPlan plan = ct::io::PlanScenario(s);
    const double L = s.units.length;
    std::printf("plan: %s after %d iterations, goal error %.3g %s, min clearance %.3f %s\n",
                ct::ToString(plan.result.status).c_str(), plan.result.iterations,
                plan.result.goal_error_position / L, s.units.length_name.c_str(),
                plan.check.min_clearance / L, s.units.length_name.c_str());
    if (!plan.converged()) return 1;

    ct::io::SimulateScenarioOptions options;
    options.plan = plan.result;  // drive this plan instead of planning again
    if (argc == 3) options.profile = argv[2];
    const ct::io::SimulationResult r = ct::io::SimulateScenario(s, options);
    if (r.status != ct::io::SimulationStatus::kSimulated) {
      std::printf("simulate: %s\n", ct::io::ToString(r.status));
      return 1;
    }
    std::printf("simulate (%s): %s; %d set points over %.1f s, max position error %.3f %s, "
                "final %.3f %s, max heading error %.2f deg\n",
                r.profile.name.c_str(), r.collided() ? "COLLIDED" : "no collision", r.trajectory.num_points(),
                r.trajectory.duration, r.summary.max_position_error / L, s.units.length_name.c_str(),
                r.summary.final_position_error / L, s.units.length_name.c_str(),
                r.summary.max_heading_error * 180 / M_PI);
    return r.collided() ? 1 : 0;
  } catch (const ct::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
