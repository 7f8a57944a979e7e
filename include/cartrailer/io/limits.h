#pragma once
// Bounds on what one command may allocate, checked from the inputs before the
// big allocations happen, so that `planner: {steps: 1000000000}` or
// `teleop --duration 1e9` is bad input (exit 2, naming the field and the
// largest value that fits) instead of a process that grows until the kernel
// kills it or an uncaught std::bad_alloc. The estimates count the dominant
// arrays (and the text of the files written); they are documented in
// ../../docs/limits.md and kept within a small factor of the real use.
#include <cstddef>
#include <string>

#include "cartrailer/io/scenario.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer::io {

// The default bound (--max-memory of plan, simulate, teleop and test).
constexpr std::size_t kDefaultMaxMemory = std::size_t{2} << 30;  // 2 GiB

// "2G", "512M", "64k", "1000000" (bytes; K, M, G are powers of 1024, case
// and a trailing "iB"/"B" ignored). Throws Error naming `flag`.
std::size_t ParseByteSize(const std::string& text, const std::string& flag);

// "1.5 GiB", "12.0 MiB", ...
std::string FormatBytes(double bytes);

// Bytes the planner allocates for `s`: the Fourier basis tables (3 points
// per step, steps x fourier_terms), the states at nodes and midpoints
// (steps x state size), the sensitivities (state size x 2 fourier_terms) and
// the Jacobians of the Newton step.
double PlanMemoryEstimate(const Scenario& s);
// Throws Error "<file>:<line>: planner.steps: ..." (or fourier_terms) with
// the largest accepted value when PlanMemoryEstimate(s) > max_bytes.
void CheckPlanMemory(const Scenario& s, std::size_t max_bytes);

// Bytes simulate needs after planning for a trajectory of `num_points` set
// points over `duration` s: the trajectory, its gains, the closed-loop log
// (one row per 5 ms lower-level period, plus the settle time) and the text of
// trajectory.csv, gains.csv and log.csv.
double SimulateMemoryEstimate(const Scenario& s, double num_points, double duration);
// Throws Error naming trajectory.set_point_interval / max_speed and the
// longest accepted duration when over max_bytes.
void CheckSimulateMemory(const Scenario& s, const Trajectory& trajectory, std::size_t max_bytes);

// The log (and the CSV text) of a run of `duration` s of the lower level at
// `period` s with `row_doubles` numbers per row: teleop and test mode. Throws
// Error naming `flag` and the longest accepted duration when over max_bytes.
void CheckRunMemory(const std::string& flag, double duration, double period, double row_doubles,
                    std::size_t max_bytes);

}  // namespace cartrailer::io
