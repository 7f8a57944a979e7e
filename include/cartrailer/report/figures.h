#pragma once
// The run figures as SVG, after the paper's Figs. 5-11 (../../docs/report.md):
// the x-y plot drawn to scale with the vehicle at its key poses, the
// positions, the steering and car orientation, the jackknife angles and the
// steering calibration function. Desired dotted, actual solid; angles in
// degrees, lengths in the scenario's unit; against time for tracked runs and
// against the path variable s for plan-only runs.
#include <Eigen/Dense>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "cartrailer/model/vehicle.h"
#include "cartrailer/report/run_data.h"

namespace cartrailer::report {

// Footprint corners of every body (car first) at state `x` (scenario units,
// radians), counter-clockwise from each body's front-right corner.
std::vector<std::array<Eigen::Vector2d, 4>> BodyPolygons(const Vehicle& vehicle, const Eigen::VectorXd& x);

// Rows of `states` (one state per row) where the car changes its direction
// of travel: the motion projected on the car's heading changes sign after at
// least `min_travel` (length unit) in the previous direction.
std::vector<int> DirectionChanges(const Eigen::MatrixXd& states, double min_travel);

// Rows of `states` at which the figures draw the vehicle: the first and last
// row, the extreme x and y of the car's rear-axle midpoint and the cusps,
// dropping any within `min_separation` of one already chosen, at most
// `max_poses`, in row order.
std::vector<int> KeyPoses(const Eigen::MatrixXd& states, double min_separation, int max_poses = 8);

// The figures of a run as (file name, SVG text): fig_xy.svg, fig_xy_time.svg,
// fig_steer_heading.svg, fig_jackknife.svg (when the vehicle has trailers)
// and fig_calibration.svg (when the run has calibration.csv).
std::vector<std::pair<std::string, std::string>> RunFigures(const RunData& run);

// The individual figures.
std::string XyFigure(const RunData& run, const StateHistory& h);
std::string PositionFigure(const RunData& run, const StateHistory& h);
std::string SteerHeadingFigure(const RunData& run, const StateHistory& h);
std::string JackknifeFigure(const RunData& run, const StateHistory& h);  // requires trailers
std::string CalibrationFigure(const CsvTable& calibration);

}  // namespace cartrailer::report
