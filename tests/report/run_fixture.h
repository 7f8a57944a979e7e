#pragma once
// Run directories for the report tests: the real `cartrailer plan` (CT_CLI)
// on a scenario of scenarios/, plus, until `cartrailer simulate` lands, a
// synthesized tracking run that follows the run-directory contract exactly
// (docs/report.md): trajectory.csv, log.csv (desired = the path resampled in
// time, true = desired plus a small smooth offset, estimated = true plus
// noise) and summary.json; and a calibration.csv from the paper's eq. (22).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cartrailer/report/run_data.h"

namespace cartrailer::report::testing {

namespace fs = std::filesystem;

// A fresh directory removed when the object goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("ct_report_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
};

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Plans scenarios/<name>.yaml once per test process with the real CLI and
// copies the run directory into `dest`.
inline void PlanRunInto(const std::string& name, const fs::path& dest) {
  static std::map<std::string, fs::path> cache;
  static TempDir base("plans");
  auto it = cache.find(name);
  if (it == cache.end()) {
    const fs::path out = base.path() / name;
    const std::string cmd = std::string("\"") + CT_CLI + "\" plan \"" + CT_SOURCE_DIR + "/scenarios/" + name +
                            ".yaml\" -o \"" + out.string() + "\" > \"" + (base.path() / (name + ".log")).string() +
                            "\" 2>&1";
    const int rc = std::system(cmd.c_str());
    ASSERT_EQ(rc, 0) << "cartrailer plan failed for " << name << ":\n" << ReadFile(base.path() / (name + ".log"));
    it = cache.emplace(name, out).first;
  }
  fs::create_directories(dest);
  fs::copy(it->second, dest, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

inline std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Adds trajectory.csv, log.csv and summary.json to a planned run directory:
// the path traversed uniformly in s over `duration` seconds, logged every
// 5 ms. Returns the number of log rows.
inline int SynthesizeTracking(const fs::path& dir, double duration = 40.0) {
  const CsvTable path = ParseCsv(ReadFile(dir / "path.csv"), "path.csv");
  std::vector<std::string> states;
  for (const std::string& n : path.names)
    if (n != "s" && n != "u1" && n != "u2") states.push_back(n);
  const std::vector<double>& s = path.Column("s");
  auto desired_at = [&](double t, const std::string& name) {
    const double sv = std::clamp(t / duration, 0.0, 1.0) * s.back();
    size_t k = std::upper_bound(s.begin(), s.end(), sv) - s.begin();
    k = std::clamp<size_t>(k, 1, s.size() - 1);
    const double a = (sv - s[k - 1]) / std::max(s[k] - s[k - 1], 1e-12);
    const std::vector<double>& c = path.Column(name);
    return c[k - 1] + std::clamp(a, 0.0, 1.0) * (c[k] - c[k - 1]);
  };
  // The true state: a small smooth offset from the desired one.
  auto offset = [&](double t, size_t j) {
    const double w = 2 * M_PI / duration;
    if (j == 0) return 0.4 * std::sin(3 * w * t) * t / duration;
    if (j == 1) return 0.3 * (1 - std::cos(2 * w * t));
    if (j == 2) return 0.02 * std::sin(5 * w * t);
    return 0.01 * std::sin((4 + j) * w * t);  // all offsets vanish at t = 0
  };
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);

  std::ostringstream log, traj;
  log << "t";
  for (const std::string& n : states) log << ',' << n << "_desired," << n << "_estimated," << n << "_true";
  log << ",speed_command,steer_command,encoder_left\n";
  traj << "t";
  for (const std::string& n : states) traj << ',' << n;
  traj << ",u1,u2\n";
  const int rows = static_cast<int>(std::lround(duration / 0.005)) + 1;
  double max_pos_err = 0.0;
  for (int r = 0; r < rows; ++r) {
    const double t = r * 0.005;
    log << Num(t);
    for (size_t j = 0; j < states.size(); ++j) {
      const double d = desired_at(t, states[j]);
      const double tr = d + offset(t, j);
      const double est = tr + (j < 2 ? 0.05 : 0.003) * noise(rng);
      log << ',' << Num(d) << ',' << Num(est) << ',' << Num(tr);
    }
    max_pos_err = std::max(max_pos_err, std::hypot(offset(t, 0), offset(t, 1)));
    log << ',' << Num(0.5) << ',' << Num(0.01) << ',' << r * 3 << '\n';
    if (r % 10 == 0) {
      traj << Num(t);
      for (const std::string& n : states) traj << ',' << Num(desired_at(t, n));
      traj << ',' << Num(desired_at(t, "u1") / duration) << ',' << Num(desired_at(t, "u2") / duration) << '\n';
    }
  }
  WriteFile(dir / "log.csv", log.str());
  WriteFile(dir / "trajectory.csv", traj.str());
  WriteFile(dir / "summary.json",
            "{\n  \"max_position_error\": " + Num(max_pos_err) + ",\n  \"final_position_error\": " +
                Num(std::hypot(offset(duration, 0), offset(duration, 1))) +
                ",\n  \"max_heading_error_deg\": 0.57,\n  \"max_jackknife_error_deg\": 1.2,\n"
                "  \"min_clearance\": 0.8,\n  \"collided\": false,\n  \"duration\": " + Num(duration) + "\n}\n");
  return rows;
}

// calibration.csv with the S_l/S_r function of the paper's eq. (22)-(24)
// (l1 = 26.5, d1 = 5.9375, d2 = 1.75 in), steering from -89 to 89 degrees.
inline int WriteCalibration(const fs::path& dir) {
  const double l1 = 26.5, d1 = 5.9375, d2 = 1.75;
  std::ostringstream o;
  o << "steer_deg,ratio\n";
  int rows = 0;
  for (int deg = -89; deg <= 89; ++deg, ++rows) {
    const double x3 = deg * M_PI / 180.0;
    double ratio = 1.0;
    if (deg != 0) {
      const double sg = x3 > 0 ? 1.0 : -1.0, a = std::abs(x3);
      const double x3l = sg * std::atan2(l1 * std::sin(a), l1 * std::cos(a) - sg * d1 * std::sin(a));
      const double x3r = sg * std::atan2(l1 * std::sin(a), l1 * std::cos(a) + sg * d1 * std::sin(a));
      ratio = (l1 - sg * d2 * std::sin(std::abs(x3l))) * std::sin(std::abs(x3r)) /
              ((l1 + sg * d2 * std::sin(std::abs(x3r))) * std::sin(std::abs(x3l)));
    }
    o << deg << ',' << Num(ratio) << '\n';
  }
  WriteFile(dir / "calibration.csv", o.str());
  return rows;
}

// The vendored charting library in the source tree.
inline std::string AssetsDir() { return std::string(CT_SOURCE_DIR) + "/third_party/uplot"; }

// Occurrences of `needle` in `text`.
inline int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + needle.size())) ++n;
  return n;
}

}  // namespace cartrailer::report::testing
