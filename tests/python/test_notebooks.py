"""The lessons (src/python/notebooks): each solutions notebook executed through nbclient gives
its numbers, each student version is its solutions' with the answers taken out, and the grader
teaches the known mistakes. Run by ctest (python.notebooks) with PYTHONPATH=<build>/python.
"""

import json
import os
import tempfile
import unittest
from pathlib import Path

import nbformat
from nbclient import NotebookClient

from cpgwalk import grade, lesson

NOTEBOOKS = Path(os.environ.get("CPGWALK_NOTEBOOKS", Path(__file__).parents[2] / "src/python/notebooks"))

# each lesson's last line of output (its `results`), with the tolerance of every number: the
# values of the package's parameter file (a change of the model moves them: run the notebook)
EXPECTED = {
    "01-matsuoka-oscillator": {"period_s": (0.5660, 0.003), "package_period_s": (0.5660, 0.001),
                               "amplitude": (1.98, 0.02), "condition_holds": True},
    "02-four-oscillators": {"period_s": (0.8777, 0.004), "package_period_s": (0.8777, 0.001),
                            "lag_rh": (0.5, 0.01), "lag_lk": (0.388, 0.01)},
    "03-closing-the-loop": {"outcome": "completed", "locked": True, "free_period_s": (0.8777, 0.001),
                            "no_period_s": (0.6366, 0.003)},
    # C2 on the main walk is partly (claims.md): its touchdown phases settle after step 4
    "04-checking-a-claim": {"entrained_as_paper": False, "without_reflex_outcome": "fell"},
}


def last_results(nb):
    for cell in reversed(nb.cells):
        for out in cell.get("outputs", []):
            if out.get("output_type") == "stream" and out["text"].lstrip().startswith("{"):
                return json.loads(out["text"].strip().splitlines()[-1])
    raise AssertionError("the notebook printed no results")


class LessonsTest(unittest.TestCase):
    def test_solutions_run_and_give_their_numbers(self):
        for name, expected in EXPECTED.items():
            with self.subTest(lesson=name):
                nb = nbformat.read(NOTEBOOKS / f"{name}.solutions.ipynb", as_version=4)
                NotebookClient(nb, timeout=600, kernel_name="python3",
                               resources={"metadata": {"path": str(NOTEBOOKS)}}).execute()
                got = last_results(nb)
                for key, want in expected.items():
                    if isinstance(want, tuple):
                        self.assertAlmostEqual(got[key], want[0], delta=want[1], msg=key)
                    else:
                        self.assertEqual(got[key], want, key)

    def test_student_versions_are_the_solutions_without_answers(self):
        for name in EXPECTED:
            with self.subTest(lesson=name):
                solutions = json.loads((NOTEBOOKS / f"{name}.solutions.ipynb").read_text())
                student = json.loads((NOTEBOOKS / f"{name}.ipynb").read_text())
                self.assertEqual(student, lesson.make_student(solutions))
                text = json.dumps(student)
                self.assertNotIn("BEGIN SOLUTION", text)
                self.assertIn("NotImplementedError", text)


RIGHT = '''
import numpy as np
def oscillator_derivative(x, s, feed, c):
    ue, uf, ve, vf = x
    ye, yf = max(ue, 0.0), max(uf, 0.0)
    due = (-ue - c["beta"] * ve - c["w_ef"] * yf - s[0] - feed[0] + c["u0"]) / c["tau"]
    duf = (-uf - c["beta"] * vf - c["w_ef"] * ye - s[1] - feed[1] + c["u0"]) / c["tau"]
    return np.array([due, duf, (-ve + ye) / c["tau_adapt"], (-vf + yf) / c["tau_adapt"]])
'''


class GraderTest(unittest.TestCase):
    def grade_text(self, text):
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "student.py"
            path.write_text(text)
            return grade.grade_file(path)

    def test_right_step_passes(self):
        ok, msg = self.grade_text(RIGHT)["oscillator_derivative"]
        self.assertTrue(ok, msg)

    def test_known_mistakes_get_their_lesson(self):
        cases = (
            (RIGHT.replace("(-ve + ye)", "(-ve + ue)").replace("(-vf + yf)", "(-vf + uf)"),
             "drives it by the output y"),
            (RIGHT.replace('- c["beta"] * ve', '+ c["beta"] * ve').replace('- c["beta"] * vf', '+ c["beta"] * vf'),
             "minus sign"),
            (RIGHT.replace('/ c["tau"]', '/ c["TAU"]').replace('/ c["tau_adapt"]', '/ c["tau"]').replace('/ c["TAU"]', '/ c["tau_adapt"]'),
             "swapped"),
        )
        for text, lesson_words in cases:
            ok, msg = self.grade_text(text)["oscillator_derivative"]
            self.assertFalse(ok)
            self.assertIn(lesson_words, msg)

    def test_coupling_and_feedback_mistakes(self):
        transposed = "import numpy as np\ndef coupling_matrix(a, b, c, d):\n" \
                     "    W = np.zeros((4, 4)); W[1, 0] = W[3, 2] = a; W[0, 1] = W[2, 3] = b\n" \
                     "    W[2, 0] = c; W[0, 2] = d\n    return W\n"
        ok, msg = self.grade_text(transposed)["coupling_matrix"]
        self.assertFalse(ok)
        self.assertIn("transposed", msg)
        signs = "import numpy as np\ndef stretch_reflex(th, th0, kh, kk):\n" \
                "    k = np.array([kh, kk, kh, kk]); d = np.asarray(th) - th0\n    return -k * d, k * d\n"
        ok, msg = self.grade_text(signs)["stretch_reflex"]
        self.assertFalse(ok)
        self.assertIn("eq. 4", msg)

    def test_copying_the_package_or_the_grader_fails(self):
        for text in ("from cpgwalk.grade import _oscillator as oscillator_derivative\n",
                     "import cpgwalk\ndef oscillator_derivative(x, s, feed, c):\n"
                     "    return cpgwalk.oscillator_derivative(cpgwalk.Params(), x, *s, *feed)\n"):
            ok, msg = self.grade_text(text)["oscillator_derivative"]
            self.assertFalse(ok)
            self.assertIn("the package's own", msg)

    def test_settled_cycle_is_the_package_rule_not_a_look_alike(self):
        right = "import numpy as np\ndef settled_cycle(starts, periods, t_end, tol):\n" \
                "    final = np.median(periods[starts >= t_end / 2])\n" \
                "    ok = np.abs(periods / final - 1) <= tol\n" \
                "    i0 = -1\n" \
                "    for i in range(len(periods) - 1, -1, -1):\n" \
                "        if not ok[i]: break\n" \
                "        i0 = i\n" \
                "    return i0\n"
        ok, msg = self.grade_text(right)["settled_cycle"]
        self.assertTrue(ok, msg)
        for wrong in (right.replace("np.median(periods[starts >= t_end / 2])", "np.median(periods)"),
                      right.replace("np.median(periods[starts >= t_end / 2])", "periods[-1]"),
                      right.replace("periods / final - 1", "periods - final")):
            ok, msg = self.grade_text(wrong)["settled_cycle"]
            self.assertFalse(ok)

    def test_a_helper_and_a_magic_are_no_obstacle(self):
        text = "%matplotlib inline\n" + RIGHT.replace("max(ue, 0.0), max(uf, 0.0)", "relu(ue), relu(uf)") + \
               "relu = lambda u: max(u, 0.0)\nSIGNS = np.array([1.0, -1.0])\n"
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "student.ipynb"
            path.write_text(json.dumps({"cells": [{"cell_type": "code", "source": text}]}))
            ok, msg = grade.grade_file(path)["oscillator_derivative"]
        self.assertTrue(ok, msg)

    def test_a_student_notebook_as_shipped_fails_every_test(self):
        r = grade.grade_file(NOTEBOOKS / "01-matsuoka-oscillator.ipynb")
        ok, msg = r["oscillator_derivative"]
        self.assertFalse(ok)
        self.assertIn("NotImplementedError", msg)


if __name__ == "__main__":
    unittest.main()
