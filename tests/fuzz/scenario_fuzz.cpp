// Fuzz harness: scenario files as `cartrailer plan` reads them, up to the
// planner: the YAML parse and every check of io/scenario.h, the memory bound
// of io/limits.h, the initial coefficients and the LQR weights. Bad input
// must end in cartrailer::Error; any other exception, a crash or a sanitizer
// report is a finding (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "cartrailer/io/limits.h"
#include "cartrailer/io/scenario.h"
#include "fuzz_check.h"
#include "cartrailer/model/error.h"

namespace ct = cartrailer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ct::io::Scenario s = ct::io::ParseScenario(text, "fuzz.yaml");
    ct::io::CheckPlanMemory(s, ct::io::kDefaultMaxMemory);
    // A coefficients file would be read from disk: the coefficients harness
    // covers its reader.
    if (s.initial_guess.coefficients_file.empty()) {
      const Eigen::VectorXd lambda = ct::io::InitialCoefficients(s);
      ct::fuzz::Check(lambda.size() == 2 * s.planner.num_terms && lambda.allFinite(),
                      "InitialCoefficients returned the wrong size or a non-finite value");
    }
    // simulate's LQR weights: a scenario the loader accepts has valid,
    // finite ones (io/scenario.cpp, CheckTrackingWeights).
    const int state_dim = s.problem.vehicle.state_dim();
    const ct::LqrWeights weights = s.tracking.Weights(state_dim);
    bool weights_valid = true;
    try {
      weights.Validate(state_dim);
    } catch (const ct::Error&) {
      weights_valid = false;
    }
    ct::fuzz::Check(weights_valid && weights.Q_diag.allFinite() && weights.R_diag.allFinite() &&
                        weights.P_N_diag.allFinite(),
                    "an accepted scenario's tracking tolerances give invalid LQR weights");
    const ct::PlanProblem in_units = s.problem.Scaled(1.0 / s.units.length);
    static_cast<void>(in_units);
  } catch (const ct::Error&) {
    // Bad input, refused as documented.
  }
  return 0;
}
