// Fuzz harness: coefficients.csv as `cartrailer plan --initial FILE` (and a
// scenario's initial_guess: {coefficients: FILE}) reads it. The first byte
// picks the number of Fourier terms the plan asks for (odd, 1 to 63); the
// rest is the file. Bad input must end in cartrailer::Error; anything else
// is a finding (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/plan_io.h"
#include "fuzz_check.h"
#include "model/error.h"

namespace ct = cartrailer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int num_terms = 2 * (data[0] % 32) + 1;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const Eigen::VectorXd lambda = ct::io::ParseCoefficientsCsv(text, "coefficients.csv", num_terms);
    ct::fuzz::Check(lambda.size() == 2 * num_terms && lambda.allFinite(),
                    "ParseCoefficientsCsv returned the wrong size or a non-finite value");
  } catch (const ct::Error&) {
    // Bad input, refused as documented.
  }
  return 0;
}
