// Convex geometry: gradients against central differences; the exact distance
// against brute-force sampling; polygon validation.
#include "cartrailer/model/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "cartrailer/model/error.h"

namespace cartrailer::geometry_test {
namespace {

const Footprint kCar{1.4, 0.35, 0.7};

// Brute force: the smallest distance between densely sampled boundary
// points of a and b (exact up to the sampling pitch), 0 when they overlap.
double SampledDistance(const ConvexPolygon& a, const ConvexPolygon& b) {
  auto overlap = [&]() {
    for (const auto& v : a.vertices()) if (b.Contains(v)) return true;
    for (const auto& v : b.vertices()) if (a.Contains(v)) return true;
    return false;
  };
  if (overlap()) return 0.0;
  auto sample = [](const ConvexPolygon& p) {
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d a0 = p.vertices()[i], a1 = p.vertices()[(i + 1) % p.size()];
      for (int k = 0; k < 400; ++k) pts.push_back(a0 + (a1 - a0) * (k / 400.0));
    }
    return pts;
  };
  const std::vector<Eigen::Vector2d> pa = sample(a), pb = sample(b);
  double best = 1e300;
  for (const auto& p : pa) for (const auto& q : pb) best = std::min(best, (p - q).squaredNorm());
  best = std::sqrt(best);
  return best;
}

// The in-place footprint polygon (the exact checks' form) is the validated
// one to the last bit: the same vertices in the same order, the same edge
// normals and offsets, whatever the polygon held before.
TEST(Geometry, FootprintPolygonInPlaceIsTheValidatedPolygonBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-50, 50), th(-7, 7);
  ConvexPolygon out = ConvexPolygon::Box(0, 1, 0, 1, "box");
  ConvexPolygon fresh;  // (empty at first: the call sizes it)
  for (int trial = 0; trial < 40; ++trial) {
    const Pose pose{Eigen::Vector2d(u(rng), u(rng)) * (trial % 5 == 0 ? 1e7 : 1.0), th(rng)};
    const Footprint fp{0.5 + 0.01 * trial, 0.1 + 0.005 * trial, 0.3 + 0.02 * trial};
    const ConvexPolygon want = FootprintPolygon(pose, fp);
    for (ConvexPolygon* got : {&out, &fresh}) {
      FootprintPolygon(pose, fp, got);
      ASSERT_EQ(got->size(), want.size());
      for (int i = 0; i < want.size(); ++i) {
        EXPECT_EQ(got->vertices()[i], want.vertices()[i]) << trial << " " << i;
        EXPECT_EQ(got->EdgeNormal(i), want.EdgeNormal(i)) << trial << " " << i;
        EXPECT_EQ(got->EdgeOffset(i), want.EdgeOffset(i)) << trial << " " << i;
      }
    }
  }
}

TEST(Geometry, SignedDistanceMatchesSampledDistanceWhenApartAndIsNegativeWhenOverlapping) {
  const ConvexPolygon box = ConvexPolygon::Box(0, 1, 0, 0.5, "box");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.5, 3.5), th(-3.14, 3.14);
  int apart = 0, overlapping = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Pose pose{{u(rng), u(rng)}, th(rng)};
    const ConvexPolygon body = FootprintPolygon(pose, kCar);
    const double d = SignedDistance(body, box);
    const double sampled = SampledDistance(body, box);
    if (sampled > 0) {
      ++apart;
      EXPECT_NEAR(d, sampled, 4e-3);  // the sampling pitch bounds the error
    } else {
      ++overlapping;
      EXPECT_LE(d, 1e-12);
    }
  }
  EXPECT_GT(apart, 5);
  EXPECT_GT(overlapping, 2);
}

TEST(Geometry, SignedDistanceAtLeastDecidesExactlyAsTheSignedDistance) {
  // A triangle, the car and a rotated pentagon against a box, at thresholds
  // around the true distance (at it, a hair either side, well below and
  // above), so that both the separating-axis shortcut and the exact
  // fallback decide.
  const ConvexPolygon box = ConvexPolygon::Box(0, 1, 0, 0.5, "box");
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-3.0, 4.0), th(-3.14, 3.14);
  int apart = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Pose pose{{u(rng), u(rng)}, th(rng)};
    std::vector<Eigen::Vector2d> shape;
    const int sides = 3 + trial % 3;
    for (int i = 0; i < sides; ++i) {
      const double a = pose.heading + 2 * M_PI * i / sides;
      shape.push_back(pose.position + 0.4 * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    const ConvexPolygon p = trial % 4 == 0 ? FootprintPolygon(pose, kCar) : ConvexPolygon(shape, "p");
    const double d = SignedDistance(p, box);
    apart += d > 0;
    for (const double c : {d, std::nextafter(d, 1e9), std::nextafter(d, -1e9), d - 0.3, d + 0.3, 0.5 * d,
                           0.0, 0.05, 1.0}) {
      EXPECT_EQ(SignedDistanceAtLeast(p, box, c), d >= c) << trial << " c " << c << " d " << d;
      EXPECT_EQ(SignedDistanceAtLeast(box, p, c), SignedDistance(box, p) >= c) << trial;
    }
  }
  EXPECT_GT(apart, 100);
}

TEST(Geometry, FootprintGapIsALowerBoundOnTheDistanceAndMinusThePenetrationWhenOverlapping) {
  const ConvexPolygon box = ConvexPolygon::Box(0, 1, 0, 0.5, "box");
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2.5, 3.5), th(-3.14, 3.14);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose pose{{u(rng), u(rng)}, th(rng)};
    const double gap = FootprintGap(pose, kCar, box, nullptr);
    const double d = SignedDistance(FootprintPolygon(pose, kCar), box);
    if (gap <= 0) {
      EXPECT_NEAR(gap, d, 1e-12);
    } else {
      EXPECT_LE(gap, d + 1e-12);
    }
  }
}

TEST(Geometry, PenetrationDepthOfAKnownOverlapIsExact) {
  // The car's rear 0.1 into the box's right side, axis-aligned.
  const ConvexPolygon box = ConvexPolygon::Box(0, 1, 0, 2, "box");
  const Pose pose{{1.0 + kCar.rear - 0.1, 1.0}, 0.0};
  EXPECT_NEAR(FootprintGap(pose, kCar, box, nullptr), -0.1, 1e-12);
  EXPECT_NEAR(SignedDistance(FootprintPolygon(pose, kCar), box), -0.1, 1e-12);
}

template <class F>
void ExpectPoseGradientMatchesCentralDifferences(F f, const Pose& pose) {
  Eigen::RowVector3d g;
  f(pose, &g);
  const double h = 1e-7;
  for (int j = 0; j < 3; ++j) {
    Pose p = pose, m = pose;
    if (j < 2) { p.position[j] += h; m.position[j] -= h; }
    else { p.heading += h; m.heading -= h; }
    const double fd = (f(p, nullptr) - f(m, nullptr)) / (2 * h);
    EXPECT_NEAR(g[j], fd, 1e-6) << "component " << j;
  }
}

TEST(Geometry, GapAndOutsideGradientsMatchCentralDifferences) {
  const ConvexPolygon box = ConvexPolygon::Box(0, 1, 0, 0.5, "box");
  const ConvexPolygon room({{-3, -3}, {4, -2.5}, {3.5, 3}, {-2, 3.5}}, "room");
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-2.0, 3.0), th(-3.1, 3.1);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose pose{{u(rng), u(rng)}, th(rng)};
    ExpectPoseGradientMatchesCentralDifferences(
        [&](const Pose& p, Eigen::RowVector3d* g) { return FootprintGap(p, kCar, box, g); }, pose);
    ExpectPoseGradientMatchesCentralDifferences(
        [&](const Pose& p, Eigen::RowVector3d* g) { return FootprintOutside(p, kCar, room, g); }, pose);
  }
}

// The overloads with the heading's axis given (the front end's checks)
// give the same numbers, and the same gradients, to the last bit.
TEST(Geometry, GapAndOutsideWithTheAxisGivenAreTheSameNumbers) {
  const ConvexPolygon box = ConvexPolygon::Box(0, 1, 0, 0.5, "box");
  const ConvexPolygon room({{-3, -3}, {4, -2.5}, {3.5, 3}, {-2, 3.5}}, "room");
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-2.5, 3.5), th(-6.3, 6.3);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose pose{{u(rng), u(rng)}, th(rng)};
    const Eigen::Vector2d axis(std::cos(pose.heading), std::sin(pose.heading));
    Eigen::RowVector3d g1, g2;
    EXPECT_EQ(FootprintGap(pose, kCar, box, &g1), FootprintGap(pose, axis, kCar, box, &g2));
    EXPECT_EQ(g1, g2);
    EXPECT_EQ(FootprintOutside(pose, kCar, room, &g1), FootprintOutside(pose, axis, kCar, room, &g2));
    EXPECT_EQ(g1, g2);
  }
}

TEST(Geometry, ClearanceInsideIsTheExactDistanceToTheWalls) {
  const ConvexPolygon room = ConvexPolygon::Box(-5, 5, -2, 2, "room");
  const Pose pose{{0.0, 2.0 - 0.35 - 0.2}, 0.0};  // 0.2 below the top wall
  EXPECT_NEAR(ClearanceInside(FootprintPolygon(pose, kCar), room), 0.2, 1e-12);
  EXPECT_NEAR(FootprintOutside(pose, kCar, room, nullptr), -0.2, 1e-12);
}

TEST(Geometry, RejectsDegenerateNonConvexAndNonFinitePolygonsNamingTheField) {
  auto message = [](auto make) {
    try {
      make();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { ConvexPolygon({{0, 0}, {1, 0}}, "obstacles[0]"); }).find("at least 3"), std::string::npos);
  EXPECT_NE(message([] { ConvexPolygon({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}, "obstacles[1]"); }).find("convex"),
            std::string::npos);
  EXPECT_NE(message([] { ConvexPolygon({{0, 0}, {1, 0}, {2, 0}}, "p"); }).find("lies on the straight line"), std::string::npos);
  EXPECT_NE(message([] { ConvexPolygon({{0, 0}, {1, std::nan("")}, {0, 1}}, "p"); }).find("finite"), std::string::npos);
  EXPECT_NE(message([] { ConvexPolygon::Box(1, 0, 0, 1, "room"); }).find("room"), std::string::npos);
  // Vertices are numbered as given, clockwise too: M (vertex 1) on the edge
  // from A to B, and a repeated B (vertices 2 and 3).
  EXPECT_NE(message([] { ConvexPolygon({{0, 0}, {0, 1}, {0, 2}, {2, 2}, {2, 0}}, "p"); }).find("vertex 1 lies"),
            std::string::npos);
  EXPECT_NE(message([] { ConvexPolygon({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}, "p"); }).find("vertex 1 lies"),
            std::string::npos);
  EXPECT_NE(message([] { ConvexPolygon({{0, 0}, {0, 2}, {2, 2}, {2, 2}, {2, 0}}, "p"); }).find("vertices 2 and 3 coincide"),
            std::string::npos);
  EXPECT_NE(message([] { ConvexPolygon({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}, "p"); }).find("at vertex 2 "),
            std::string::npos);
  // Clockwise input is accepted and reoriented.
  const ConvexPolygon cw({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, "cw");
  EXPECT_TRUE(cw.Contains({0.5, 0.5}));
  EXPECT_FALSE(cw.Contains({1.5, 0.5}));
}

// The sub-step turn's sine and cosine against the math library: within
// two units in the last place below kSmallAngle (dense, and at its ends),
// the library's own values beyond it.
TEST(Geometry, SinCosOfSmallAngleAgreesWithTheMathLibraryToRounding) {
  const double ulp = std::numeric_limits<double>::epsilon();
  for (int i = -30000; i <= 30000; ++i) {
    const double d = i * (kSmallAngle / 30000.0);
    double s, c;
    SinCosOfSmallAngle(d, &s, &c);
    EXPECT_LE(std::abs(s - std::sin(d)), 2.0 * ulp * std::abs(std::sin(d))) << d;
    EXPECT_LE(std::abs(c - std::cos(d)), 2.0 * ulp) << d;
  }
  for (double d : {std::nextafter(kSmallAngle, 1.0), -0.3, 1.0, -2.5, 100.0}) {
    double s, c;
    SinCosOfSmallAngle(d, &s, &c);
    EXPECT_EQ(s, std::sin(d)) << d;
    EXPECT_EQ(c, std::cos(d)) << d;
  }
  double s, c;
  SinCosOfSmallAngle(std::numeric_limits<double>::quiet_NaN(), &s, &c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// A turned set of heading cosines and sines against the set evaluated at the
// new state: each a few units in the last place off, at headings of every
// quadrant and turns up to kSmallAngle and beyond it.
TEST(Geometry, HeadingCosSinTurnedEqualsTheSetAtTheNewStateToRounding) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> heading(-7.0, 7.0), turn(-0.3, 0.3);
  const int nb = 4;
  for (int r = 0; r < 2000; ++r) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3 + nb), y = x;
    for (int b = 0; b < nb; ++b) {
      x[StateIndex::Heading(b)] = heading(rng);
      y[StateIndex::Heading(b)] = x[StateIndex::Heading(b)] + turn(rng);
    }
    HeadingCosSin from, turned, set;
    from.Set(x, nb);
    turned.Turn(from, x, y, nb);
    set.Set(y, nb);
    for (int b = 0; b < nb; ++b) {
      EXPECT_NEAR(turned.cos[b], std::cos(y[StateIndex::Heading(b)]), 1e-15);
      EXPECT_NEAR(turned.sin[b], std::sin(y[StateIndex::Heading(b)]), 1e-15);
      EXPECT_EQ(set.cos[b], std::cos(y[StateIndex::Heading(b)]));
      EXPECT_EQ(set.sin[b], std::sin(y[StateIndex::Heading(b)]));
    }
  }
}

}  // namespace
}  // namespace cartrailer::geometry_test
