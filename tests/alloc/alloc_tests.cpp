// Counts heap allocations in every function whose header says it allocates
// nothing (STYLE.md rule 6; grep -ri "allocat" src/): the planner
// iteration's inner loop (RK4 with sensitivities plus the constraint rows at
// every node), the tracking law, the trajectory lookup, dead reckoning and one
// 5 ms lower-level tick.
//
// Why a separate executable: it replaces the global operator new (C++
// allocations) and, through the linker's --wrap (see tests/CMakeLists.txt),
// malloc/calloc/realloc (Eigen's aligned_malloc calls std::malloc directly),
// which must not affect the shared cartrailer_tests binary. The counters only
// count while a Counting scope is open on the calling thread, so gtest's own
// allocations outside it do not matter.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <string>

#include "cartrailer/control/lqr.h"
#include "cartrailer/control/tracking.h"
#include "cartrailer/estimate/dead_reckoning.h"
#include "cartrailer/io/pipeline.h"
#include "cartrailer/io/scenario.h"
#include "cartrailer/model/error.h"
#include "cartrailer/model/geometry.h"
#include "cartrailer/plan/constraints.h"
#include "cartrailer/plan/fourier_basis.h"
#include "cartrailer/plan/front_end.h"
#include "cartrailer/plan/path_integrator.h"
#include "cartrailer/sim/lower_level.h"
#include "cartrailer/trajectory/trajectory.h"

namespace {

thread_local bool g_counting = false;
thread_local long g_allocations = 0;

void Note() {
  if (g_counting) ++g_allocations;
}

}  // namespace

extern "C" {
void* __real_malloc(std::size_t size);
void* __real_calloc(std::size_t n, std::size_t size);
void* __real_realloc(void* p, std::size_t size);
void* __wrap_malloc(std::size_t size) {
  Note();
  return __real_malloc(size);
}
void* __wrap_calloc(std::size_t n, std::size_t size) {
  Note();
  return __real_calloc(n, size);
}
void* __wrap_realloc(void* p, std::size_t size) {
  Note();
  return __real_realloc(p, size);
}
}

// The replaceable allocation functions; the array, nothrow and aligned forms
// of libstdc++ all end in these two.
void* operator new(std::size_t size) {
  Note();
  // __real_malloc: the wrapped malloc would count this allocation twice.
  if (void* p = __real_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t align) {
  Note();
  std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace cartrailer {
namespace {

// Allocations made by f() on this thread.
template <class F>
long AllocationsOf(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations;
}

// The counters themselves: a test that cannot fail is a defect, so first
// show that each channel is seen.
TEST(AllocationCounter, SeesOperatorNewStdStringAndEigen) {
  // Through a volatile pointer: the compiler may otherwise elide a
  // new/delete pair.
  static int* volatile sink = nullptr;
  EXPECT_EQ(AllocationsOf([] {
              sink = new int(1);
              delete sink;
            }),
            1);
  EXPECT_GE(AllocationsOf([] {
              std::string s(100, 'x');
              EXPECT_EQ(s.size(), 100u);
            }),
            1);
  EXPECT_GE(AllocationsOf([] {
              Eigen::VectorXd v(50);
              v.setZero();
              EXPECT_EQ(v.sum(), 0.0);
            }),
            1);
  EXPECT_EQ(AllocationsOf([] { Eigen::Vector3d v = Eigen::Vector3d::Zero(); (void)v; }), 0);
}

TEST(RequireAllocation, ALiteralOrLazyMessageAllocatesNothingWhenTheCheckHolds) {
  EXPECT_EQ(AllocationsOf([] { Require(true, "never built"); }), 0);
  const int n = 3;
  EXPECT_EQ(AllocationsOf([&] { Require(n == 3, [&] { return "n = " + std::to_string(n); }); }), 0);
  // ... and still says what failed.
  try {
    Require(n == 4, [&] { return "n = " + std::to_string(n) + "; expected 4"; });
    FAIL() << "Require(false, ...) did not throw";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "n = 3; expected 4");
  }
}

struct Planned {
  io::Scenario scenario;
  io::ScenarioPlan plan;
  io::TrajectoryAndGains tg;
};

// The paper's dock scenario, planned once for the whole file.
const Planned& Dock() {
  static const Planned* p = [] {
    auto* q = new Planned;
    q->scenario = io::LoadScenario(std::string(CT_SOURCE_DIR) + "/scenarios/dock_trailer.yaml");
    q->plan = io::PlanScenario(q->scenario);
    q->tg = io::MakeTrajectory(q->scenario, q->plan.result);
    return q;
  }();
  return *p;
}

TEST(VehicleAllocation, DriveColumnWithAndWithoutJacobianAllocatesNothing) {
  const Planned& d = Dock();
  ASSERT_TRUE(d.plan.converged());
  const Vehicle& v = d.scenario.problem.vehicle;
  const Eigen::VectorXd x = d.plan.result.nodes.col(d.plan.result.nodes.cols() / 2);
  Eigen::VectorXd f1(v.state_dim());
  Eigen::MatrixXd J(v.state_dim(), v.state_dim());
  EXPECT_EQ(AllocationsOf([&] { v.DriveColumn(x, &f1, nullptr); }), 0);
  EXPECT_EQ(AllocationsOf([&] { v.DriveColumn(x, &f1, &J); }), 0);
  std::vector<double> c(v.num_bodies()), s(v.num_bodies());
  for (int b = 0; b < v.num_bodies(); ++b) {
    c[b] = std::cos(x[StateIndex::Heading(b)]);
    s[b] = std::sin(x[StateIndex::Heading(b)]);
  }
  EXPECT_EQ(AllocationsOf([&] { v.DriveColumn(c.data(), s.data(), 0.1, &f1); }), 0);
}

// The reverse shots' tracker runs at every step of every shot.
TEST(FrontEndAllocation, ReversePathTrackerSteerRateAllocatesNothing) {
  const Planned& d = Dock();
  const Vehicle& v = d.scenario.problem.vehicle;
  const ReversePathTracker tracker(v, 0.1, 0.05, {0.0, 0.01, -0.01}, {1.2});
  const Eigen::VectorXd x = d.plan.result.nodes.col(d.plan.result.nodes.cols() / 2);
  const Pose reference{Eigen::Vector2d(1.0, 2.0), 0.4};
  double rate = 0;
  EXPECT_EQ(AllocationsOf([&] { rate = tracker.SteerRate(x, reference, 0.008); }), 0);
  EXPECT_TRUE(std::isfinite(rate));
}

// The exact checks' footprint polygon, written in place: nothing once it
// holds four vertices (CheckPath places every body at every configuration).
TEST(GeometryAllocation, FootprintPolygonInPlaceAllocatesNothingOnceSized) {
  const Pose pose{Eigen::Vector2d(1.0, 2.0), 0.3};
  const Footprint fp{1.4, 0.35, 0.7};
  ConvexPolygon out;
  FootprintPolygon(pose, fp, &out);
  EXPECT_EQ(AllocationsOf([&] { FootprintPolygon(pose, fp, &out); }), 0);
  EXPECT_EQ(out.size(), 4);
}

// What a planner iteration's inner loop works on: the dock's plan, its
// integrator and constraint rows, and the rows' buffers sized before.
struct DockLoop {
  const Planned& d = Dock();
  const PlanProblem& problem = d.scenario.problem;
  const PlannerOptions& po = d.scenario.planner;
  const FourierBasis basis{po.num_terms};
  PathIntegrator integrator{problem.vehicle, basis, po.num_steps};
  const ConstraintSet constraints{problem, po.tighten_angle, po.tighten_length};
  const Eigen::VectorXd& lambda = d.plan.result.coefficients;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(constraints.size());
  Eigen::MatrixXd Jc = Eigen::MatrixXd::Zero(constraints.size(), problem.vehicle.state_dim());
};

// One planner iteration's inner loop by the forward sensitivities
// (PlannerOptions::reverse_jacobian false): IntegrateWithSensitivity over
// all N steps with the constraint rows and their Jacobians at every node
// and the steering half-step, on a workspace sized before (as planner.cpp
// does). The default adjoint pass's forward integration: the next test.
TEST(PlannerAllocation, OneIterationsSensitivityAndConstraintLoopAllocatesNothing) {
  DockLoop L;
  ASSERT_TRUE(L.d.plan.converged());
  ASSERT_GT(L.constraints.size(), 0);
  ASSERT_EQ(L.lambda.size(), L.integrator.num_coefficients());
  Eigen::VectorXd J_steer(L.basis.num_terms());
  Eigen::RowVectorXd g(L.integrator.num_coefficients());
  double sum = 0.0;
  int visited = 0;
  auto iteration = [&] {
    L.integrator.IntegrateWithSensitivity(L.problem.start, L.lambda,
                                          [&](int k, const Eigen::VectorXd& x, const SensitivityMatrix& S) {
                                            L.constraints.Evaluate(x, &L.c, &L.Jc);
                                            g.noalias() = L.Jc.row(0) * S;
                                            if (k < L.integrator.num_steps()) {
                                              sum += L.integrator.SteerHalfStep(x[StateIndex::kSteer], L.lambda,
                                                                                k, &J_steer);
                                            }
                                            sum += g.sum() + L.c.sum();
                                            ++visited;
                                          });
  };
  iteration();  // the first call may size the constraint set's pose buffers
  visited = 0;
  EXPECT_EQ(AllocationsOf(iteration), 0);
  EXPECT_EQ(visited, L.po.num_steps + 1);
  EXPECT_TRUE(std::isfinite(sum));
}

// The adjoint pass's forward integration (PathIntegrator::IntegrateForAdjoint)
// with the constraint rows and their Jacobians at every node: nothing after
// its first call, which sizes the stages' storage. Adjoint itself sizes
// its outputs and is not claimed.
TEST(PlannerAllocation, TheAdjointPassesForwardIntegrationAllocatesNothingAfterItsFirstCall) {
  DockLoop L;
  ASSERT_TRUE(L.d.plan.converged());
  double sum = 0.0;
  int visited = 0;
  auto pass = [&] {
    L.integrator.IntegrateForAdjoint(L.problem.start, L.lambda, [&](int, const Eigen::VectorXd& x) {
      L.constraints.Evaluate(x, &L.c, &L.Jc);
      sum += L.c.sum() + L.Jc.sum();
      ++visited;
    });
  };
  pass();
  visited = 0;
  EXPECT_EQ(AllocationsOf(pass), 0);
  EXPECT_EQ(visited, L.po.num_steps + 1);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(TrackingAllocation, TrackingLawAndTrackingLawAtAllocateNothing) {
  const Planned& d = Dock();
  ASSERT_TRUE(d.tg.ok());
  const Trajectory& t = d.tg.trajectory;
  const FiniteHorizonLqrResult& gains = d.tg.gains;
  const Eigen::VectorXd x = t.x_d.col(3) + Eigen::VectorXd::Constant(t.x_d.rows(), 0.01);
  const Eigen::VectorXd x_d = t.x_d.col(3);
  const Eigen::Vector2d u_ff = t.u_ff.col(3);
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  EXPECT_EQ(AllocationsOf([&] { u = TrackingLaw(x, x_d, u_ff, gains.K[3]); }), 0);
  EXPECT_TRUE(u.allFinite());
  EXPECT_EQ(AllocationsOf([&] { u = TrackingLawAt(t, gains, 0.5 * t.duration, x); }), 0);
  EXPECT_TRUE(u.allFinite());
}

TEST(TrajectoryAllocation, EvaluateTrajectoryIntoSizedOutputsAllocatesNothing) {
  const Planned& d = Dock();
  const Trajectory& t = d.tg.trajectory;
  Eigen::VectorXd x_d(t.x_d.rows());
  Eigen::Vector2d u_ff;
  int k = -1;
  EXPECT_EQ(AllocationsOf([&] {
              for (double time = -1.0; time < t.duration + 1.0; time += 0.013) {
                EvaluateTrajectory(t, time, &x_d, &u_ff);
                k = SetPointInterval(t, time);
              }
            }),
            0);
  EXPECT_EQ(k, t.num_points() - 2);
}

// FiniteHorizonLqr sizes its outputs before the recursion and says the loop
// allocates nothing: then doubling the horizon adds exactly the N more gain
// matrices K_k (one allocation each, the cost-to-go ping-pongs in two slots)
// and nothing per step of the recursion.
TEST(LqrAllocation, TheRecursionAllocatesNothingPerStep) {
  const int n = 5, m = 2;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
  A(0, 2) = 0.05;
  A(1, 3) = 0.05;
  A(3, 4) = -0.02;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, m);
  B(0, 0) = 0.05;
  B(2, 1) = 0.05;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd R = 0.1 * Eigen::MatrixXd::Identity(m, m);
  FiniteHorizonLqrOptions o;
  o.keep_cost_to_go = false;
  auto allocations = [&](int N) {
    const std::vector<Eigen::MatrixXd> As(N, A), Bs(N, B);
    FiniteHorizonLqrResult r;
    const long count = AllocationsOf([&] { r = FiniteHorizonLqr(As, Bs, Q, R, Q, o); });
    EXPECT_EQ(r.status, LqrStatus::kSuccess);
    return count;
  };
  const long a100 = allocations(100), a200 = allocations(200);
  EXPECT_EQ(a200 - a100, 100) << a100 << " allocations for N = 100, " << a200 << " for N = 200";
}

EncoderCounts CountsFor(const Vehicle& v) {
  EncoderCounts c;
  c.jackknife.assign(v.num_trailers(), 0);
  return c;
}

TEST(EstimateAllocation, DeadReckoningUpdateAllocatesNothing) {
  const Planned& d = Dock();
  const Vehicle& v = d.scenario.problem.vehicle;
  EncoderCounts counts = CountsFor(v);
  DeadReckoning dr(v, EncoderSpec{}, d.tg.trajectory.x_d.col(0), counts);
  EXPECT_EQ(AllocationsOf([&] {
              for (int k = 1; k <= 200; ++k) {
                counts.drive += 7;
                counts.steer += (k % 3) - 1;
                for (auto& j : counts.jackknife) j += 1;
                dr.Update(counts);
              }
            }),
            0);
  EXPECT_EQ(dr.num_updates(), 200);
}

TEST(EstimateAllocation, DeadReckoningUpdateWithJackknifeFusionAllocatesNothing) {
  const Planned& d = Dock();
  const Vehicle& v = d.scenario.problem.vehicle;
  EncoderCounts counts = CountsFor(v);
  DeadReckoningOptions o;
  o.front_wheel_distance = true;
  o.geometry.wheelbase = v.params().wheelbase;
  o.jackknife_fusion = true;
  DeadReckoning dr(v, EncoderSpec{}, d.tg.trajectory.x_d.col(0), counts, o);
  EXPECT_EQ(AllocationsOf([&] {
              for (int k = 1; k <= 200; ++k) {
                counts.front_left += 3;
                counts.front_right += 4;
                counts.steer += (k % 3) - 1;
                for (auto& j : counts.jackknife) j += (k % 5 == 0) ? 1 : 0;  // an edge every 5 updates
                dr.Update(counts);
              }
            }),
            0);
  EXPECT_EQ(dr.num_updates(), 200);
  EXPECT_EQ(dr.num_edges(), 40 * v.num_trailers());
}

TEST(LowerLevelAllocation, OneFiveMillisecondTickAllocatesNothing) {
  const Planned& d = Dock();
  const Vehicle& v = d.scenario.problem.vehicle;
  EncoderCounts counts = CountsFor(v);
  LowerLevel lower(v, LowerLevelConfig{}, d.tg.trajectory.x_d.col(0), counts);
  Setpoints sp;
  sp.drive_position = 0.01;
  sp.drive_rate = 0.1;
  sp.steer = 0.1;
  MotorCommand m;
  lower.Tick(counts, sp);  // first tick: no derivative yet
  counts.drive += 5;
  EXPECT_EQ(AllocationsOf([&] { m = lower.Tick(counts, sp); }), 0);
  EXPECT_GT(m.drive, 0.0);
}

}  // namespace
}  // namespace cartrailer
