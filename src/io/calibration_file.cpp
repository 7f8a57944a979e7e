#include "cartrailer/io/calibration_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "cartrailer/io/plan_io.h"
#include "cartrailer/model/error.h"

namespace cartrailer::io {

CalibrationFile ReadCalibrationFile(const std::string& path) { return ParseCalibrationFile(ReadText(path), path); }

CalibrationFile ParseCalibrationFile(const std::string& text, const std::string& path) {
  constexpr double kDeg = M_PI / 180.0;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not JSON (" + e.what() + "); give a calibration.json written by `cartrailer calibrate -o DIR`");
  }
  auto number = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>())) {
      throw Error(path + ": " + key + " is missing or not a finite number; give a calibration.json written by "
                  "`cartrailer calibrate -o DIR`");
    }
    return j[key].get<double>();
  };
  CalibrationFile f;
  f.estimate = number("estimate_deg") * kDeg;
  f.truth = number("true_deg") * kDeg;
  if (j.contains("inside_table") && !j["inside_table"].is_boolean()) {
    throw Error(path + ": inside_table is not true or false; give a calibration.json written by "
                "`cartrailer calibrate -o DIR`");
  }
  f.inside_table = j.value("inside_table", false);
  return f;
}

}  // namespace cartrailer::io
