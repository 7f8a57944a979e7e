// Time of ComputeTrackingGains (linearize + discretize every set point, then
// the Riccati recursion; paper IV-A, IV-B step 8) per 1000 set points, for
// the CATmobile with 0, 1 and 2 trailers; and of the recursion alone.
#include "../tests/common/catmobile.h"
#include <benchmark/benchmark.h>

#include <cmath>

#include "cartrailer/control/linearization.h"
#include "cartrailer/control/lqr.h"
#include "cartrailer/control/tracking.h"
#include "cartrailer/trajectory/trajectory.h"

namespace cartrailer {
namespace {

constexpr double kInch = 0.0254;
constexpr double kDeg = M_PI / 180.0;
constexpr int kSetPoints = 1000;

// The CATmobile of paper-experiments.md (tests/common/catmobile.h).
Vehicle CatMobile(int num_trailers) { return test_support::Catmobile(num_trailers); }

// A winding forward-backward path (Euler-integrated on a fine grid; only
// its shape matters here), retimed, cut to exactly kSetPoints set points.
Trajectory BenchTrajectory(const Vehicle& vehicle) {
  const int N = 2000;
  const int n = vehicle.state_dim();
  Eigen::MatrixXd nodes(n, N + 1), inputs(2, N + 1);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int k = 0; k <= N; ++k) {
    const double s = static_cast<double>(k) / N;
    const Eigen::Vector2d u(8.0 * std::sin(2 * M_PI * s), 2 * M_PI * 10 * kDeg * std::sin(6 * M_PI * s));
    nodes.col(k) = x;
    inputs.col(k) = u;
    x += vehicle.Derivative(x, u) / N;
  }
  Trajectory traj = GenerateTrajectory(vehicle, nodes, inputs, TrajectoryOptions{});
  if (traj.num_points() > kSetPoints) {
    traj.times.conservativeResize(kSetPoints);
    traj.s.conservativeResize(kSetPoints);
    traj.path_rate.conservativeResize(kSetPoints);
    traj.x_d.conservativeResize(Eigen::NoChange, kSetPoints);
    traj.xdot_d.conservativeResize(Eigen::NoChange, kSetPoints);
    traj.u_ff.conservativeResize(Eigen::NoChange, kSetPoints);
    traj.duration = traj.times[kSetPoints - 1];
  }
  return traj;
}

LqrWeights Weights(int n) {
  LqrWeights w;
  w.Q_diag = Eigen::VectorXd::Constant(n, 1.0 / std::pow(5 * kDeg, 2));
  w.Q_diag[StateIndex::kX] = w.Q_diag[StateIndex::kY] = 1.0 / std::pow(0.02, 2);
  w.R_diag = Eigen::Vector2d(1.0 / std::pow(0.15, 2), 1.0 / std::pow(0.5, 2));
  w.P_N_diag = w.Q_diag;
  return w;
}

void BM_ComputeTrackingGains(benchmark::State& state) {
  const Vehicle vehicle = CatMobile(static_cast<int>(state.range(0)));
  const Trajectory traj = BenchTrajectory(vehicle);
  const LqrWeights weights = Weights(vehicle.state_dim());
  for (auto _ : state) {
    FiniteHorizonLqrResult gains = ComputeTrackingGains(vehicle, traj, weights);
    benchmark::DoNotOptimize(gains.K.data());
  }
  state.counters["set_points"] = traj.num_points();
  state.SetItemsProcessed(state.iterations() * traj.num_points());
}
BENCHMARK(BM_ComputeTrackingGains)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// The backward recursion of eqs. (15)-(16) alone on the same 999 steps.
void BM_RiccatiRecursion(benchmark::State& state) {
  const Vehicle vehicle = CatMobile(static_cast<int>(state.range(0)));
  const Trajectory traj = BenchTrajectory(vehicle);
  const LqrWeights weights = Weights(vehicle.state_dim());
  std::vector<Eigen::MatrixXd> A, B;
  for (int k = 0; k + 1 < traj.num_points(); ++k) {
    const LinearizedDynamics lin = Linearize(vehicle, traj.x_d.col(k), traj.u_ff.col(k));
    DiscreteDynamics d = Discretize(lin.A, lin.B, traj.dt);
    A.push_back(d.A);
    B.push_back(d.B);
  }
  const Eigen::MatrixXd Q = weights.Q_diag.asDiagonal(), R = weights.R_diag.asDiagonal(),
                        P_N = weights.P_N_diag.asDiagonal();
  for (auto _ : state) {
    FiniteHorizonLqrResult gains = FiniteHorizonLqr(A, B, Q, R, P_N);
    benchmark::DoNotOptimize(gains.K.data());
  }
  state.SetItemsProcessed(state.iterations() * traj.num_points());
}
BENCHMARK(BM_RiccatiRecursion)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cartrailer

BENCHMARK_MAIN();
