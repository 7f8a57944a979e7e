// Fuzz harness: coefficients.csv as `cartrailer plan --initial FILE` (and a
// scenario's initial_guess: {coefficients: FILE}) reads it, and the round
// trip through the writer (CoefficientsCsv): what plan writes, plan
// --initial and simulate's plan reuse must read back exactly.
//
// Input: the first byte's low 5 bits pick the number of Fourier terms the
// plan asks for (odd, 1 to 63). With its high bit clear the rest is the file;
// with it set the rest is raw doubles (the coefficients, zeros past the end,
// non-finite ones as 0: a plan has none), written and read back. Bad input
// must end in cartrailer::Error; anything else is a finding
// (docs/fuzzing.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_check.h"
#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"

namespace ct = cartrailer;

namespace {

// Writes `lambda` as plan does and reads it back: it must come back exactly.
void CheckRoundTrip(const Eigen::VectorXd& lambda, int num_terms) {
  ct::PlanResult written;
  written.coefficients = lambda;
  const std::string text = ct::io::CoefficientsCsv(written);
  Eigen::VectorXd back;
  bool read = true;
  try {
    back = ct::io::ParseCoefficientsCsv(text, "coefficients.csv", num_terms);
  } catch (const ct::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    read = false;
  }
  ct::fuzz::Check(read, "a coefficients.csv that CoefficientsCsv wrote is refused");
  ct::fuzz::Check(back == lambda, "a coefficients.csv that CoefficientsCsv wrote reads back different values");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int num_terms = 2 * (data[0] % 32) + 1;
  const bool raw = (data[0] & 0x80) != 0;
  ++data;
  --size;
  if (raw) {
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * num_terms);
    for (Eigen::Index i = 0; i < lambda.size() && 8 * static_cast<std::size_t>(i) + 8 <= size; ++i) {
      double v;
      std::memcpy(&v, data + 8 * i, sizeof v);
      lambda[i] = std::isfinite(v) ? v : 0.0;
    }
    CheckRoundTrip(lambda, num_terms);
    return 0;
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Eigen::VectorXd lambda = ct::io::ParseCoefficientsCsv(text, "coefficients.csv", num_terms);
    ct::fuzz::Check(lambda.size() == 2 * num_terms && lambda.allFinite(),
                    "ParseCoefficientsCsv returned the wrong size or a non-finite value");
    CheckRoundTrip(lambda, num_terms);
  } catch (const ct::Error&) {
    // Bad input, refused as documented.
  }
  return 0;
}
