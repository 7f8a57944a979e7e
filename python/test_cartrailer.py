"""The Python module against the C++ program: `python3 -m unittest
test_cartrailer` with PYTHONPATH holding the built module (CTest's
python_unittest sets it and CT_CLI, CT_SOURCE_DIR)."""
import csv
import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import cartrailer

SOURCE_DIR = os.environ["CT_SOURCE_DIR"]
CLI = os.environ["CT_CLI"]
DOCK = os.path.join(SOURCE_DIR, "scenarios", "dock_trailer.yaml")


class PlanMatchesTheProgram(unittest.TestCase):
    """plan() of the paper's dock scenario is `cartrailer plan`'s plan.

    Both plan a copy whose improvement has a wall-time bound far above its
    run: the default bound (2 s) is a safety net that a sanitized build on a
    loaded machine can reach (0.9 s on an idle one), and where it is reached
    depends on the clock, not on the scenario."""

    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.mkdtemp(prefix="cartrailer_py_")
        with open(DOCK) as f:
            text = f.read()
        assert "\nplanner:\n" in text
        dock = os.path.join(tempfile.mkdtemp(prefix="cartrailer_py_in_"), "dock_trailer.yaml")
        with open(dock, "w") as f:
            f.write(text.replace("\nplanner:\n", "\nplanner:\n  improve_time_limit: 600\n", 1))
        cls.scenario = cartrailer.load_scenario(dock)
        cls.result = cartrailer.plan(cls.scenario)
        subprocess.run([CLI, "plan", dock, "-o", cls.out], check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(cls.out, "plan.json")) as f:
            cls.plan_json = json.load(f)
        with open(os.path.join(cls.out, "path.csv")) as f:
            cls.path = list(csv.DictReader(f))

    def test_status_and_iterations_equal_the_programs(self):
        self.assertEqual(self.result["status"], "converged")
        self.assertEqual(self.result["status"], self.plan_json["status"])
        self.assertEqual(self.result["iterations"], self.plan_json["iterations"])
        self.assertEqual(self.result["integrated_from"], self.plan_json["integrated_from"])
        self.assertEqual(self.result["integrated_from"], "start")

    def test_path_equals_the_programs_path_csv_within_1e_12(self):
        r, unit = self.result, self.scenario.length_unit
        nodes, inputs = r["nodes"], r["inputs"]
        self.assertEqual(nodes.shape, (self.scenario.vehicle.state_dim, len(self.path)))
        names = self.scenario.vehicle.state_names
        worst = 0.0
        for k, row in enumerate(self.path):
            for i, name in enumerate(names):
                scale = unit if name in ("x", "y") else 1.0
                worst = max(worst, abs(nodes[i, k] / scale - float(row[name])))
            worst = max(worst, abs(inputs[0, k] / unit - float(row["u1"])))
            worst = max(worst, abs(inputs[1, k] - float(row["u2"])))
        self.assertLessEqual(worst, 1e-12)

    def test_coefficients_equal_the_programs(self):
        with open(os.path.join(self.out, "coefficients.csv")) as f:
            rows = list(csv.DictReader(f))
        c = self.result["coefficients"]
        M = len(rows)
        self.assertEqual(c.shape, (2 * M,))
        for i, row in enumerate(rows):
            self.assertLessEqual(abs(c[i] - float(row["speed"])), 1e-12)
            self.assertLessEqual(abs(c[M + i] - float(row["steer_rate"])), 1e-12)

    def test_goal_is_reached(self):
        r, s = self.result, self.scenario
        end = r["nodes"][:, -1]
        # The goal error, recomputed from the returned arrays.
        self.assertAlmostEqual(math.hypot(*(end[:2] - s.goal[:2])), r["goal_error_position"], delta=1e-12)
        self.assertLess(r["goal_error_position"], 1e-3 * s.vehicle.wheelbase)
        self.assertLess(np.max(np.abs(end[2:] - s.goal[2:])), 1e-3)

    def test_exact_check_has_no_violation_and_keeps_the_margin(self):
        r = self.result
        self.assertLessEqual(max(r["steer_excess"], r["jackknife_excess"], 0.0), 0.0)
        self.assertFalse(r["collided"])
        self.assertGreaterEqual(r["min_clearance"], r["clearance_margin"])
        self.assertEqual(r["max_violation"], 0.0)
        self.assertEqual(self.plan_json["max_violation"], 0.0)
        self.assertAlmostEqual(r["min_clearance"] / self.scenario.length_unit, self.plan_json["min_clearance"],
                               delta=1e-12)

    def test_attempts_are_reported(self):
        self.assertGreaterEqual(len(self.result["attempts"]), 1)
        self.assertIn("converged", [a["status"] for a in self.result["attempts"]])
        # The scenario's own guess: no front-end search behind it.
        self.assertEqual([a["search"] for a in self.result["attempts"] if a["kind"] == "given"], [""])


class VehicleModel(unittest.TestCase):
    def setUp(self):
        self.v = cartrailer.load_scenario(DOCK).vehicle

    def test_rhs_of_a_straight_configuration_drives_straight(self):
        n = self.v.state_dim
        x = np.zeros(n)
        x[3:] = 0.3  # every heading 0.3 rad, steer 0: aligned
        xdot = self.v.rhs(x, np.array([2.0, 0.1]))
        expected = np.zeros(n)
        expected[0], expected[1], expected[2] = 2 * math.cos(0.3), 2 * math.sin(0.3), 0.1
        np.testing.assert_allclose(xdot, expected, atol=1e-15)

    def test_footprints_turn_with_the_headings(self):
        n = self.v.state_dim
        x = np.zeros(n)
        a = self.v.footprints(x)
        self.assertEqual(a.shape, (self.v.num_trailers + 1, 4, 2))
        x[3:] = math.pi / 2  # the whole train turned a quarter about the rear axle's midpoint
        b = self.v.footprints(x)
        np.testing.assert_allclose(b[..., 0], -a[..., 1], atol=1e-12)
        np.testing.assert_allclose(b[..., 1], a[..., 0], atol=1e-12)

    def test_bad_state_size_raises_naming_the_size(self):
        with self.assertRaisesRegex(cartrailer.Error, "state_dim"):
            self.v.rhs(np.zeros(2), np.zeros(2))


class Simulate(unittest.TestCase):
    def test_nominal_run_tracks_without_collision(self):
        s = cartrailer.load_scenario(DOCK)
        r = cartrailer.simulate(s, profile="nominal", seed=1)
        self.assertEqual(r["status"], "simulated")
        self.assertFalse(r["collided"])
        rows = len(r["t"])
        self.assertEqual(r["x_true"].shape, (s.vehicle.state_dim, rows))
        # The summary's figure recomputed from the log's arrays.
        err = np.hypot(*(r["x_true"][:2] - r["x_desired"][:2]))
        self.assertAlmostEqual(err.max(), r["max_position_error"], delta=1e-12)

    def test_unknown_profile_is_an_error(self):
        with self.assertRaisesRegex(cartrailer.Error, "profile"):
            cartrailer.simulate(cartrailer.load_scenario(DOCK), profile="bumpy")

    def test_missing_file_is_an_error(self):
        with self.assertRaises(cartrailer.Error):
            cartrailer.load_scenario(os.path.join(SOURCE_DIR, "no_such.yaml"))


if __name__ == "__main__":
    unittest.main()
