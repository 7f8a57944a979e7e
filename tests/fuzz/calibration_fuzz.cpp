// Fuzz harness: calibration.json as `cartrailer simulate --calibration FILE`
// reads it (io/calibration_file.h). Bad input must end in cartrailer::Error;
// any other exception, a crash or a sanitizer report is a finding
// (docs/fuzzing.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "cartrailer/io/calibration_file.h"
#include "cartrailer/model/error.h"

namespace ct = cartrailer;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ct::io::CalibrationFile f = ct::io::ParseCalibrationFile(text, "calibration.json");
    ct::fuzz::Check(std::isfinite(f.estimate) && std::isfinite(f.truth), "an accepted angle is not finite");
  } catch (const ct::Error&) {
    // Bad input, refused as documented.
  }
  return 0;
}
