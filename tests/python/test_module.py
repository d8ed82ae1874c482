"""The Python module against the program: the same parameters give the same bytes.

Run by ctest (python.module): python3 -m unittest with PYTHONPATH=<build>/python and
CPGWALK_BINARY naming the program. Each test asserts numbers of the model, not that a call ran.
"""

import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import cpgwalk

BINARY = os.environ.get("CPGWALK_BINARY", "cpgwalk")


def run_cli(*args, cwd):
    subprocess.run([BINARY, *args], cwd=cwd, check=True, capture_output=True)


class ParamsTest(unittest.TestCase):
    def test_values_are_the_package_file(self):
        p = cpgwalk.Params()
        self.assertEqual(p.get("cpg.tau"), 0.10)  # Table II, A1
        self.assertEqual(p.get("sim.ts"), 0.0005)  # Sec. IV
        self.assertEqual(p.get("cpg.adaptation_input"), "y")
        self.assertIn("feedback.k_h", cpgwalk.Params.keys())

    def test_set_validates_as_the_command_line(self):
        p = cpgwalk.Params()
        p.set("cpg.u0", 4.5)
        self.assertEqual(p.get("cpg.u0"), 4.5)
        with self.assertRaises(ValueError) as e:
            p.set("cpg.tau", -1.0)
        msg = str(e.exception)
        self.assertIn("cpg.tau", msg)
        self.assertIn("-1", msg)
        self.assertNotIn("\n", msg)
        self.assertEqual(p.get("cpg.tau"), 0.10)  # unchanged by the refused value
        with self.assertRaises(ValueError):
            p.set("cpg.no_such_key", 1.0)
        with self.assertRaises(ValueError):
            p.set("cpg.u0", "five")
        with self.assertRaises(TypeError):
            p.set("cpg.u0", [5.0])
        with self.assertRaises(ValueError):
            p.set("cpg.u0", float("nan"))
        p.set("cpg.u0", np.float32(4.25))  # numpy numbers are numbers
        self.assertEqual(p.get("cpg.u0"), 4.25)
        with self.assertRaises(ValueError):  # a quote cannot smuggle a valid word past the check
            p.set("cpg.adaptation_input", 'u" # x')
        self.assertIsInstance(p.get("limits.hip_deg"), float)  # a real key reads as a real
        with self.assertRaises(TypeError):
            cpgwalk.walk(p, 1.0, feedback=None)
        with self.assertRaises(ValueError):
            cpgwalk.walk(p, 1e-6)  # as the program: durations from 1 ms

    def test_to_toml_loads_back_to_the_same_values(self):
        p = cpgwalk.Params()
        p.set("feedback.k_h", 3.25)
        p.set("init.hip_pitch_deg", 11.742033333333334)  # degrees: the radians read back exactly
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "p.toml")
            with open(path, "w") as f:
                f.write(p.to_toml())
            q = cpgwalk.Params.load(path)
        for key in cpgwalk.Params.keys():
            self.assertEqual(p.get(key), q.get(key), key)
        self.assertEqual(cpgwalk.walk(p, 0.5).log_csv(), cpgwalk.walk(q, 0.5).log_csv())


class SameNumbersAsTheProgramTest(unittest.TestCase):
    def test_cpg_csv_is_the_programs_byte_for_byte(self):
        p = cpgwalk.Params()
        run = cpgwalk.simulate_cpg(p, 2.0)
        with tempfile.TemporaryDirectory() as d:
            run_cli("cpg", "--duration", "2", "--out", "c.csv", cwd=d)
            with open(os.path.join(d, "c.csv")) as f:
                self.assertEqual(run["csv"], f.read())
        cols = run["columns"]
        self.assertEqual(len(cols["t"]), 401)  # every log_every = 5 ms over 2 s
        self.assertTrue(math.isnan(run["diverged_at"]))
        np.testing.assert_array_equal(cols["theta_hat_lh"], cols["y_e_lh"] - cols["y_f_lh"])

    def test_walk_log_and_summary_are_the_programs(self):
        p = cpgwalk.Params()
        w = cpgwalk.walk(p, duration=2.0)
        with tempfile.TemporaryDirectory() as d:
            run_cli("walk", "--duration", "2", "--quiet", "--out", "w.csv",
                    "--summary", "s.json", cwd=d)
            with open(os.path.join(d, "w.csv")) as f:
                self.assertEqual(w.log_csv(), f.read())
            with open(os.path.join(d, "s.json")) as f:
                cli_text = f.read()
        cli = json.loads(cli_text)
        self.assertEqual(w.summary_json(), cli_text)  # byte for byte: no wall time in either
        self.assertEqual(w.outcome, "completed")
        self.assertAlmostEqual(w.t_end, 2.0)
        self.assertEqual(w.gait["speed_mps"], cli["speed_mps"])
        self.assertEqual(len(w.log["t"]), 401)


class PythonCpgTest(unittest.TestCase):
    """A CPG written in Python drives the walker through the same loop."""

    class Wrapped:
        """the package's network called from Python: the package's walk to the bit"""

        def __init__(self, p):
            self.net = cpgwalk.PackageCpg(p)
            self.calls = 0

        def step(self, x, feed_e, feed_f, dt):
            self.calls += 1
            return self.net.step(x, feed_e, feed_f, dt)

    def test_the_package_cpg_from_python_gives_the_package_walk(self):
        p = cpgwalk.Params()
        cpg = self.Wrapped(p)
        w = cpgwalk.walk(p, 1.0, cpg=cpg)
        self.assertEqual(w.log_csv(), cpgwalk.walk(p, 1.0).log_csv())
        self.assertEqual(cpg.calls, 2001)  # one step per 0.5 ms sample, samples 0..2000

    def test_numpy_matsuoka_walks_as_the_package(self):
        p = cpgwalk.Params()
        mine = cpgwalk.walk(p, 2.0, cpg=cpgwalk.MatsuokaCpg(p)).log
        ref = cpgwalk.walk(p, 2.0).log
        for col in ("trunk_x", "theta_hat_lh", "theta_hat_rk"):
            np.testing.assert_allclose(mine[col], ref[col], rtol=0, atol=1e-9, err_msg=col)

    def test_student_step_is_checked_against_the_package(self):
        p = cpgwalk.Params()
        net = cpgwalk.PackageCpg(p)
        x = net.initial_state()
        fe, ff = cpgwalk.stretch_reflex(p, [0.1, 0.2, -0.1, 0.05])
        np.testing.assert_allclose(cpgwalk.MatsuokaCpg(p).step(x, fe, ff, 5e-4),
                                   net.step(x, fe, ff, 5e-4), rtol=0, atol=1e-15)
        np.testing.assert_array_equal(cpgwalk.weight_matrix(p), net.weights)

    def test_a_failing_step_ends_the_walk_as_a_result(self):
        p = cpgwalk.Params()

        class Raises:
            def step(self, x, fe, ff, dt):
                raise ArithmeticError("my bug")

        class ReturnsNan:
            def step(self, x, fe, ff, dt):
                y = np.array(x)
                y[5] = np.nan
                return y

        class WrongShape:
            def step(self, x, fe, ff, dt):
                return x[:4]

        class TwoDimensional:
            def step(self, x, fe, ff, dt):
                return np.reshape(x, (4, 4))

        cases = ((Raises(), "my bug"), (ReturnsNan(), "cpg_lk_uf"), (WrongShape(), "16 real numbers"),
                 (TwoDimensional(), "one dimension"))
        for cpg, cause in cases:
            w = cpgwalk.walk(p, 1.0, cpg=cpg)
            self.assertEqual(w.outcome, "diverged")
            self.assertEqual(w.t_end, 0.0)
            self.assertIn("sample 0", w.reason)
            self.assertIn(cause, w.reason)
            self.assertNotIn("\n", w.reason)
        with self.assertRaises(TypeError):
            cpgwalk.walk(p, 1.0, cpg=object())

        class Interrupted:
            def step(self, x, fe, ff, dt):
                raise KeyboardInterrupt

        with self.assertRaises(KeyboardInterrupt):  # Ctrl-C stops the walk, not swallowed
            cpgwalk.walk(p, 1.0, cpg=Interrupted())


class MeasuresTest(unittest.TestCase):
    def test_gait_and_claim_measures_of_a_walk(self):
        p = cpgwalk.Params()
        w = cpgwalk.walk(p, 20.0)
        self.assertEqual(w.outcome, "completed")
        self.assertTrue(w.paper_verdict["walks"], w.paper_verdict["failed"])
        self.assertTrue(w.verdict["walks"], w.verdict["failed"])
        e = w.entrainment
        self.assertTrue(e["locked"])
        # C2's rule written a second way: the NO period and the touchdown phases both settled
        # by the step the paper allows (the main walk's phases settle later: C2 is partly)
        settled = 0 <= e["no_step"] <= e["by_step"] and 0 <= e["phase_step"] <= e["by_step"]
        self.assertEqual(e["entrained_as_paper"], settled)
        # the NO period against the crossings computed a second way, from the log
        up = cpgwalk.zero_crossings(w.log["t"], w.log["theta_hat_lh"])
        second_half = np.diff(up[up > 10.0])
        self.assertAlmostEqual(float(np.median(second_half)), e["no_period_s"], delta=0.01)
        self.assertGreater(w.gait["speed_mps"], 0.1)


if __name__ == "__main__":
    unittest.main()
