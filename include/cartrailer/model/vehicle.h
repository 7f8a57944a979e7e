#pragma once
// Kinematics of a car towing n off-axle hitched trailers (n = 0, 1, 2, ...).
//
// State (paper eq. 21 extended with trailers, ../docs/model.md):
//   (x, y, steer, heading_0, heading_1, ..., heading_n)
// where (x, y) is the midpoint of the car's rear axle, steer the angle of the
// virtual front wheel, heading_0 the car's orientation and heading_i the
// orientation of trailer i. Inputs: u = (speed, steer_rate), the speed of the
// car's rear-axle midpoint and the steering rate. The system is driftless and
// affine in u: xdot = f(x) u (paper eq. 1).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace cartrailer {

// Named indices into a state vector. Never index a state with a bare number.
struct StateIndex {
  static constexpr int kX = 0;
  static constexpr int kY = 1;
  static constexpr int kSteer = 2;
  // Orientation of body `body` (0 = car, i = trailer i).
  static constexpr int Heading(int body) { return 3 + body; }
};

// Named indices into an input vector.
struct InputIndex {
  static constexpr int kSpeed = 0;
  static constexpr int kSteerRate = 1;
};
constexpr int kNumInputs = 2;

// One trailer behind the body in front of it.
struct TrailerParams {
  // M(i-1): offset of the hitch behind the axle midpoint of the body in front
  // (positive = behind). Length unit. 0 is on-axle hitching.
  double hitch_offset = 0.0;
  // L(i): distance from the hitch (tongue tip) to this trailer's axle. > 0.
  double hitch_to_axle = 0.0;
  // Distance from the axle back to the trailer's rear end. >= 0.
  double rear_overhang = 0.0;
  // Full width of the trailer's footprint. > 0.
  double width = 0.0;
};

struct VehicleParams {
  // L0: distance between the car's rear and front axles. > 0.
  double wheelbase = 0.0;
  // Distance from the rear axle back to the rear bumper. >= 0.
  double rear_overhang = 0.0;
  // Distance from the front axle forward to the front bumper. >= 0.
  double front_overhang = 0.0;
  // Full width of the car. > 0.
  double width = 0.0;
  // Trailers, front to back. Empty for the car alone.
  std::vector<TrailerParams> trailers;
};

// A planar pose: reference point and orientation (rad).
struct Pose {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading = 0.0;
};

// A body's footprint rectangle in its own frame: along the body's axis from
// -rear to +front measured from its axle midpoint, and +-width/2 across.
struct Footprint {
  double front = 0.0;
  double rear = 0.0;
  double width = 0.0;
};

class Vehicle {
 public:
  // Throws Error naming the offending field when a parameter is out of range.
  explicit Vehicle(VehicleParams params);

  const VehicleParams& params() const { return params_; }
  int num_trailers() const { return static_cast<int>(params_.trailers.size()); }
  int num_bodies() const { return num_trailers() + 1; }
  int state_dim() const { return 3 + num_bodies(); }

  // Names of the state components: x, y, steer, heading0, heading1, ...
  std::vector<std::string> StateNames() const;

  // Jackknife angle i (1-based trailer index): heading(i-1) - heading(i).
  static double Jackknife(const Eigen::VectorXd& x, int trailer) {
    return x[StateIndex::Heading(trailer - 1)] - x[StateIndex::Heading(trailer)];
  }

  // The drive column f1(x) of f(x) (the steering column is e_steer), and its
  // state Jacobian J_f1_x (state_dim x state_dim), paper eq. (1) and the A(t)
  // of eq. (12): A = u_speed * J_f1_x. `J_f1_x` may be null.
  void DriveColumn(const Eigen::VectorXd& x, Eigen::VectorXd* f1,
                   Eigen::MatrixXd* J_f1_x) const;

  // The same drive column (and its state Jacobian when `J_f1_x` is not
  // null) from each body's heading cosine and sine (cos_heading[b],
  // sin_heading[b], b = 0..num_trailers()) and the steering angle's
  // tangent, as a caller that has them at hand computes it: the front
  // end's search turns them from one stage of its integration to the next
  // (HeadingCosSin in geometry.h) and tests the same states for collisions
  // with them. The hitch angles' sines and cosines come from the
  // angle-difference identities, so the column equals the one above to
  // rounding (the one above takes std::sin and std::cos of the hitch
  // angles: the planner's iterates do not change with this). No
  // transcendental function is evaluated, and nothing is allocated when
  // `f1` (and `J_f1_x`) are sized already.
  void DriveColumn(const double* cos_heading, const double* sin_heading, double tan_steer, Eigen::VectorXd* f1,
                   Eigen::MatrixXd* J_f1_x = nullptr) const;

  // The input matrix f(x), state_dim x 2.
  Eigen::MatrixXd InputMatrix(const Eigen::VectorXd& x) const;

  // xdot = f(x) u.
  Eigen::VectorXd Derivative(const Eigen::VectorXd& x, const Eigen::Vector2d& u) const;

  // Speed of every body's axle midpoint per unit car speed, v_i in the model
  // of ../docs/model.md (v_0 = 1).
  Eigen::VectorXd AxleSpeedRatios(const Eigen::VectorXd& x) const;

  // Pose of each body's axle midpoint. When `J_pose_x` is not null it receives
  // one 3 x state_dim Jacobian per body, rows (px, py, heading).
  void BodyPoses(const Eigen::VectorXd& x, std::vector<Pose>* poses,
                 std::vector<Eigen::MatrixXd>* J_pose_x) const;

  // Hitch point (tongue tip) of trailer i (1-based).
  Eigen::Vector2d HitchPoint(const Eigen::VectorXd& x, int trailer) const;

  // Footprint of body `body` in its own frame.
  Footprint BodyFootprint(int body) const;

  // Returns a copy with every length multiplied by `factor` (used to
  // normalize positions by the wheelbase, paper IV-B step 4).
  Vehicle Scaled(double factor) const;

 private:
  // The drive column's recursion (both DriveColumn) from the car's heading
  // cosine and sine and each hitch angle's sine and cosine.
  void DriveColumnOf(double cos_heading0, double sin_heading0, const double* sin_b, const double* cos_b,
                     double tan_steer, Eigen::VectorXd* f1, Eigen::MatrixXd* J_f1_x) const;

  VehicleParams params_;
};

}  // namespace cartrailer
