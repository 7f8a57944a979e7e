#include "cartrailer/io/plan_io.h"

#include <algorithm>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <chrono>
#include <iostream>
#include <thread>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"

namespace cartrailer::io {

namespace {

std::string Why() { return std::strerror(errno); }

// Writes `contents` to a new file `path` and fsyncs it; throws Error with
// strerror (`shown` names the file in the message).
void WriteAndSync(const std::string& path, const std::string& contents, const std::string& shown) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(shown + ": cannot create the file (" + Why() + ")");
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? Why() : "no progress";
      ::close(fd);
      throw Error(shown + ": cannot write the file (" + why + ")");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = Why();
    ::close(fd);
    throw Error(shown + ": cannot flush the file to disk (" + why + ")");
  }
  if (::close(fd) != 0) throw Error(shown + ": cannot write the file (" + Why() + ")");
}

void SyncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw Error(dir + ": cannot open the directory to flush it (" + Why() + ")");
  const int rc = ::fsync(fd);
  const std::string why = rc != 0 ? Why() : "";
  ::close(fd);
  if (rc != 0) throw Error(dir + ": cannot flush the directory to disk (" + why + ")");
}

// `dir` split into its parent (never empty) and its last name, without a
// trailing slash: "runs/a/" -> ("runs", "a").
std::pair<std::filesystem::path, std::string> ParentAndName(const std::string& dir) {
  namespace fs = std::filesystem;
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") {
    throw Error(dir + ": give the output folder by its name (e.g. -o runs/park), not '.' or '/'");
  }
  fs::path parent = p.parent_path();
  if (parent.empty()) parent = ".";
  return {parent, name};
}

// The files a cartrailer run folder holds (plan, simulate, report and
// calibrate write them; report's figures are fig_*.svg).
bool IsRunFile(const std::string& name) {
  static const char* const kNames[] = {"scenario.yaml", "path.csv",      "coefficients.csv", "plan.json",
                                       "summary.json",  "trajectory.csv", "gains.csv",        "log.csv",
                                       "report.html",   "calibration.csv", "calibration.json"};
  for (const char* n : kNames) {
    if (name == n) return true;
  }
  const std::string svg = ".svg";
  return name.rfind("fig_", 0) == 0 && name.size() > 4 + svg.size() &&
         name.compare(name.size() - svg.size(), svg.size(), svg) == 0;
}

// A temporary file of OutputSet::Commit, left by a run that was killed:
// ".<run file>.tmp.<pid>".
bool IsRunTemporary(const std::string& name) {
  if (name.empty() || name[0] != '.') return false;
  const size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at <= 1 || at + 5 >= name.size()) return false;
  for (size_t i = at + 5; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return false;
  }
  return IsRunFile(name.substr(1, at - 1));
}

}  // namespace

void RequireRunFolder(const std::string& dir, const std::vector<std::string>& also) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::path(dir);
  if (!fs::is_directory(fs::symlink_status(target, ec))) return;  // nothing there (or not a folder: Publish says so)
  // The folder is replaced as a whole: only an earlier run's folder (the
  // names a run writes, or `also`) may go, never a user's files or folders.
  std::vector<std::string> foreign;
  fs::directory_iterator it(target, ec);
  for (const fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    const bool listed = std::find(also.begin(), also.end(), n) != also.end();
    if (listed || IsRunFile(n) || IsRunTemporary(n)) continue;
    std::error_code type_ec;
    foreign.push_back(n + (fs::is_directory(fs::symlink_status(it->path(), type_ec)) ? "/" : ""));
  }
  if (ec) throw Error(dir + ": cannot read the folder to replace (" + ec.message() + ")");
  if (!foreign.empty()) {
    std::sort(foreign.begin(), foreign.end());
    std::string list;
    for (size_t i = 0; i < foreign.size() && i < 5; ++i) list += (i ? ", " : "") + foreign[i];
    if (foreign.size() > 5) list += ", ... (" + std::to_string(foreign.size()) + " in all)";
    throw Error(dir + ": holds what no cartrailer run writes (" + list +
                "); -o replaces the whole folder, so they would be lost. Give a new folder, or move them out");
  }
}

void OutputSet::Add(const std::string& name, std::string contents) {
  files_.emplace_back(name, std::move(contents));
}

void OutputSet::Commit(const std::string& dir) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output directory (" + ec.message() + ")");
  const std::string tag = ".tmp." + std::to_string(::getpid());
  std::vector<std::pair<fs::path, fs::path>> moves;
  auto clean = [&] {
    for (const auto& m : moves) fs::remove(m.first, ec);
  };
  try {
    for (const auto& [name, contents] : files_) {
      const fs::path final_path = fs::path(dir) / name;
      const fs::path tmp = fs::path(dir) / ("." + name + tag);
      moves.emplace_back(tmp, final_path);
      WriteAndSync(tmp.string(), contents, final_path.string());
    }
    for (const auto& [tmp, final_path] : moves) {
      if (::rename(tmp.c_str(), final_path.c_str()) != 0) {
        throw Error(final_path.string() + ": cannot move into place (" + Why() + ")");
      }
    }
    SyncDirectory(dir);
  } catch (...) {
    clean();
    throw;
  }
}

void OutputSet::Publish(const std::string& dir) const {
  namespace fs = std::filesystem;
  const auto [parent, name] = ParentAndName(dir);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error(parent.string() + ": cannot create the output's parent directory (" + ec.message() + ")");
  const fs::path target = parent / name;
  const bool replace = fs::exists(fs::symlink_status(target));
  if (replace && !fs::is_directory(fs::status(target, ec))) {
    throw Error(dir + ": exists and is not a directory; give a folder name for -o");
  }
  if (replace) {
    std::vector<std::string> names;
    for (const auto& f : files_) names.push_back(f.first);
    RequireRunFolder(dir, names);
  }
  // Temporary folders of runs that were killed (the caller holds the lock,
  // so no other run is writing one now).
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("." + name + ".tmp.", 0) == 0 || n.rfind("." + name + ".old.", 0) == 0) fs::remove_all(e.path(), ec);
  }
  std::string tmpl = (parent / ("." + name + ".tmp.XXXXXX")).string();
  if (::mkdtemp(tmpl.data()) == nullptr) {
    throw Error(parent.string() + ": cannot create a temporary folder for the output (" + Why() + ")");
  }
  const fs::path tmp(tmpl);
  // mkdtemp makes it private (0700); a run folder gets the usual mode.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(tmp.c_str(), 0777 & ~mask);
  try {
    for (const auto& [file, contents] : files_) WriteAndSync((tmp / file).string(), contents, (target / file).string());
    SyncDirectory(tmp.string());
    if (!replace) {
      if (::rename(tmp.c_str(), target.c_str()) != 0) throw Error(dir + ": cannot move the output into place (" + Why() + ")");
    } else if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
        throw Error(dir + ": cannot swap the new output into place (" + Why() + ")");
      }
      // No atomic exchange here: the old folder goes aside first, so a
      // reader sees it whole, or nothing, or the new one.
      const fs::path aside = parent / ("." + name + ".old." + std::to_string(::getpid()));
      if (::rename(target.c_str(), aside.c_str()) != 0) throw Error(dir + ": cannot move the old output aside (" + Why() + ")");
      if (::rename(tmp.c_str(), target.c_str()) != 0) {
        const std::string why = Why();
        if (::rename(aside.c_str(), target.c_str()) != 0) {
          throw Error(dir + ": cannot move the output into place (" + why + "); the old one is in " + aside.string());
        }
        throw Error(dir + ": cannot move the output into place (" + why + ")");
      }
      fs::rename(aside, tmp, ec);  // deleted below with the temporary name
    }
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  SyncDirectory(parent.string());
  // After the exchange the temporary name holds the old folder.
  fs::remove_all(tmp, ec);
}

OutputLock::OutputLock(const std::string& dir, double timeout_s) {
  namespace fs = std::filesystem;
  const auto [parent, name] = ParentAndName(dir);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error(parent.string() + ": cannot create the output's parent directory (" + ec.message() + ")");
  const std::string lock = (parent / ("." + name + ".lock")).string();
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(lock + ": cannot open the lock file of " + dir + " (" + Why() + ")");
  const auto t0 = std::chrono::steady_clock::now();
  bool said = false;
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK && errno != EINTR) {
      const std::string why = Why();
      ::close(fd_);
      throw Error(lock + ": cannot lock (" + why + ")");
    }
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (waited >= timeout_s) {
      ::close(fd_);
      throw Error(dir + ": another cartrailer run has been writing this folder for " +
                  std::to_string(static_cast<int>(waited)) + " s (lock " + lock + "); try again when it is done");
    }
    if (!said) {
      std::cerr << "waiting for another cartrailer run writing " << dir << " (lock " << lock << ")\n";
      said = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

std::string ReadText(const std::string& path, std::size_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(path + ": cannot open the file (" + std::strerror(errno) + "); check the path");
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};
  struct stat st;
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    throw Error(path + ": is a directory; give a file");
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path + ": cannot read the file (" + std::strerror(errno) + ")");
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      throw Error(path + ": longer than " + std::to_string(max_bytes >> 20) +
                  " MiB, the limit for input files; is it the right file?");
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

std::string Printable(const std::string& text, std::size_t max_chars) {
  std::string out;
  for (const char ch : text) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += ch;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

std::string ExactNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

std::string PathCsv(const Scenario& s, const PlanResult& r) {
  std::ostringstream out;
  const int bodies = s.problem.vehicle.num_bodies();
  out << "s,x,y,steer";
  for (int b = 0; b < bodies; ++b) out << ",heading" << b;
  out << ",u1,u2\n";
  const int N = static_cast<int>(r.nodes.cols()) - 1;
  for (int k = 0; k <= N; ++k) {
    out << ExactNumber(static_cast<double>(k) / N);
    out << "," << ExactNumber(r.nodes(StateIndex::kX, k) / s.units.length);
    out << "," << ExactNumber(r.nodes(StateIndex::kY, k) / s.units.length);
    out << "," << ExactNumber(r.nodes(StateIndex::kSteer, k));
    for (int b = 0; b < bodies; ++b) out << "," << ExactNumber(r.nodes(StateIndex::Heading(b), k));
    out << "," << ExactNumber(r.inputs(InputIndex::kSpeed, k) / s.units.length);
    out << "," << ExactNumber(r.inputs(InputIndex::kSteerRate, k)) << "\n";
  }
  return out.str();
}

std::string CoefficientsCsv(const PlanResult& r) {
  std::ostringstream out;
  const int M = static_cast<int>(r.coefficients.size()) / 2;
  out << "term,speed,steer_rate\n";
  for (int i = 0; i < M; ++i) {
    out << i << "," << ExactNumber(r.coefficients[i]) << "," << ExactNumber(r.coefficients[M + i]) << "\n";
  }
  return out.str();
}

Eigen::VectorXd ReadCoefficientsCsv(const std::string& path, int num_terms) {
  return ParseCoefficientsCsv(ReadText(path), path, num_terms);
}

namespace {

// A whole cell (spaces and a CR around it allowed) as a double. strtod, not
// std::stod: stod throws out_of_range for a subnormal such as 1e-310, which
// CoefficientsCsv writes for a coefficient that small (found by
// tests/fuzz/coefficients_fuzz.cpp), so a plan's own file was refused.
bool ParseCell(const std::string& cell, double* value) {
  const char* begin = cell.c_str();
  char* end = nullptr;
  *value = std::strtod(begin, &end);
  if (end == begin) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0';
}

}  // namespace

Eigen::VectorXd ParseCoefficientsCsv(const std::string& text, const std::string& path, int num_terms) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line.rfind("term,speed,steer_rate", 0) != 0) {
    throw Error(path + ":1: expected the header 'term,speed,steer_rate' (a coefficients.csv of cartrailer plan)");
  }
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(2 * num_terms);
  int rows = 0;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    ++rows;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    std::istringstream ls(line);
    std::string a, b, c;
    if (!std::getline(ls, a, ',') || !std::getline(ls, b, ',') || !std::getline(ls, c, ',')) {
      throw Error(where + "expected term,speed,steer_rate");
    }
    double term, vs, vr;
    if (!ParseCell(a, &term) || !ParseCell(b, &vs) || !ParseCell(c, &vr)) {
      throw Error(where + "expected numbers, got '" + Printable(line) + "'");
    }
    if (!std::isfinite(vs) || !std::isfinite(vr)) throw Error(where + "coefficients must be finite");
    if (!(term >= 0) || term != std::floor(term)) {
      throw Error(where + "the term index must be a whole number >= 0, got '" + Printable(a) + "'");
    }
    // A file with fewer terms pads with zeros; extra terms are truncated.
    if (term < num_terms) {
      const int i = static_cast<int>(term);
      lambda[i] = vs;
      lambda[num_terms + i] = vr;
    }
  }
  if (rows == 0) throw Error(path + ": no coefficients in the file");
  return lambda;
}

PathCheck CheckPlan(const Scenario& s, const PlanResult& r) {
  Eigen::MatrixXd all(r.nodes.rows(), r.nodes.cols() + r.midpoints.cols());
  all << r.nodes, r.midpoints;
  return CheckPath(s.problem, all);
}


double PathLength(const PlanResult& r) {
  const auto xy = [](const Eigen::MatrixXd& m, Eigen::Index k) {
    return Eigen::Vector2d(m(StateIndex::kX, k), m(StateIndex::kY, k));
  };
  double length = 0.0;
  for (Eigen::Index k = 0; k + 1 < r.nodes.cols(); ++k) {
    if (k < r.midpoints.cols()) {
      length += (xy(r.midpoints, k) - xy(r.nodes, k)).norm() + (xy(r.nodes, k + 1) - xy(r.midpoints, k)).norm();
    } else {
      length += (xy(r.nodes, k + 1) - xy(r.nodes, k)).norm();
    }
  }
  return length;
}

nlohmann::json PlanJson(const Scenario& s, const PlanResult& r, const PathCheck& c) {
  using nlohmann::json;
  const double L = s.units.length;
  const double A = s.units.angle;
  json j;
  j["scenario"] = s.name;
  j["status"] = ToString(r.status);
  j["converged"] = r.status == PlanStatus::kConverged;
  j["best_iterate"] = r.status != PlanStatus::kConverged;
  j["iterations"] = r.iterations;
  j["wall_time_ms"] = r.wall_time_ms;
  j["units"] = {{"length", s.units.length_name}, {"angle", s.units.angle_name}};
  // "goal": the path is integrated from the goal (PathOrigin), and the goal
  // errors are those at the start; a reader of coefficients.csv needs it.
  j["integrated_from"] = ToString(r.origin);
  j["goal_error"] = r.goal_error_position / L;
  j["goal_error_angle"] = r.goal_error_angle / A;
  const double margin = s.problem.clearance_margin;
  const double vio = std::max({0.0, c.steer_excess / A, c.jackknife_excess / A,
                               (margin - c.min_clearance) / L});
  j["max_violation"] = vio;
  j["min_clearance"] = c.min_clearance / L;
  j["min_wall_clearance"] = c.min_wall_clearance < 1e299 ? json(c.min_wall_clearance / L) : json(nullptr);
  j["min_obstacle_clearance"] =
      c.min_obstacle_clearance < 1e299 ? json(c.min_obstacle_clearance / L) : json(nullptr);
  j["clearance_margin"] = margin / L;
  j["collided"] = c.collided;
  j["max_steer"] = r.nodes.row(StateIndex::kSteer).cwiseAbs().maxCoeff() / A;
  j["cusps"] = CountCusps(r);
  j["path_length"] = PathLength(r) / L;
  j["fourier_terms"] = r.coefficients.size() / 2;
  j["basis"] = ToString(r.basis);
  j["steps"] = r.nodes.cols() - 1;
  json stages = json::array();
  for (const StageResult& st : r.stages) {
    json js;
    js["name"] = st.name;
    js["status"] = ToString(st.status);
    js["iterations"] = st.iterations;
    js["wall_time_ms"] = st.wall_time_ms;
    json res = json::array(), vio_h = json::array(), goal = json::array(), step = json::array();
    for (const IterationRecord& it : st.history) {
      res.push_back(it.residual_norm);
      vio_h.push_back(it.violation);
      goal.push_back(it.goal_error);
      step.push_back(it.step);
    }
    js["residual_norm"] = res;
    js["violation"] = vio_h;
    js["goal_error"] = goal;
    js["step"] = step;
    stages.push_back(js);
  }
  j["stages"] = stages;
  json attempts = json::array();
  for (const PlanAttempt& a : r.attempts) {
    json attempt = {{"kind", a.kind},         {"status", ToString(a.status)}, {"iterations", a.iterations},
                    {"wall_time_ms", a.wall_time_ms}, {"detail", a.detail}};
    if (!a.search.empty()) attempt["search"] = a.search;
    attempts.push_back(attempt);
  }
  j["attempts"] = attempts;
  j["front_end"] = {{"searches", r.front_end.runs},
                    {"found", r.front_end.found},
                    {"nodes_expanded", r.front_end.nodes_expanded},
                    {"wall_time_ms", r.front_end.wall_time_ms},
                    {"status", r.front_end.last_status}};
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

std::string Summary(const Scenario& s, const PlanResult& r, const PathCheck& c) {
  std::ostringstream m;
  m << s.name << ": " << ToString(r.status) << (r.status == PlanStatus::kConverged ? "" : " (best iterate written)")
    << " in " << r.iterations << " iterations, " << Num(r.wall_time_ms) << " ms; goal error "
    << Num(r.goal_error_position / s.units.length) << " " << s.units.length_name << ", ";
  // (without a room or obstacles there is nothing to clear: the check's
  // clearance is its "infinite" 1e300)
  if (s.problem.room || !s.problem.obstacles.empty()) {
    m << "min clearance " << Num(c.min_clearance / s.units.length) << " " << s.units.length_name;
  } else {
    m << "no room or obstacles to clear";
  }
  m << ", " << CountCusps(r) << " cusps";
  if (r.status != PlanStatus::kConverged && !r.stages.empty() && !r.stages.back().history.empty()) {
    double best = 1e300;
    for (const IterationRecord& it : r.stages.back().history) best = std::min(best, it.residual_norm);
    m << "; NOT CONVERGED: best residual norm " << Num(best) << ", max violation "
      << Num(PlanJson(s, r, c)["max_violation"].get<double>()) << " (see plan.json)";
    if (!r.message.empty()) m << ": " << r.message;
  }
  return m.str();
}

}  // namespace cartrailer::io
