#pragma once
// A generated benchmark family whose instances are feasible by construction
// (../../docs/benchmark.md). Each instance is made by driving the vehicle
// model from a start along a few forward/reverse segments within the limits
// (the witness), taking the end as the goal, and then placing the room and
// the obstacles around the witness's swept footprint with at least the
// clearance margin, the nearest within one to three margins of it. The
// scenario never contains the witness; the planner must find its own path.
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

namespace cartrailer::io {

// The family names: parallel_park, dock, corridor, parking_lot, cluttered,
// mixed (a random one of the five before it per instance), open (long
// drives in a yard with room to spare, 0-3 trailers), street (a full-size
// car turning round in a walled street by a three- or five-point turn).
const std::vector<std::string>& GeneratorFamilies();

struct GeneratedScenario {
  std::string name;          // file stem: <family>_<index>
  std::string family;        // as asked for
  std::string drawn_family;  // the family actually drawn (differs for mixed)
  std::string yaml;          // the scenario file's text
  std::string length_unit;   // the scenario's length unit ("inch" or "meter")
  double unit_length = 1.0;  // metres per scenario length unit
  // The witness: states as columns in SI units (metres, radians), as in the
  // loaded scenario's problem; column 0 is the start, the last the goal.
  Eigen::MatrixXd witness;
  // Largest displacement of any footprint corner between consecutive witness
  // columns (metres): the checks at the columns hold between them up to this.
  double max_sample_motion = 0.0;
  double clearance_margin = 0.0;  // metres
  // Tightening of the witness inside the limits (rad).
  double steer_tightening = 0.0;
  double jackknife_tightening = 0.0;
  int attempts = 0;  // draws until one passed every check
};

// Instance `index` of `family` for `seed`: the same arguments give the same
// bytes on every platform (own distributions over std::mt19937_64). Throws
// Error for an unknown family or a negative index; every returned instance
// has passed CheckPath of its loaded scenario along its witness.
GeneratedScenario GenerateScenario(const std::string& family, int index, std::uint64_t seed);

// The witness as CSV: s,x,y,steer,heading0,... with s the car's rear-axle arc
// length; lengths in the scenario's unit, angles in radians.
std::string WitnessCsv(const GeneratedScenario& g);

}  // namespace cartrailer::io
