"""Grades a student's CPG code by tests against the package's C++ (``python3 -m cpgwalk.grade``).

    python3 -m cpgwalk.grade lesson.ipynb        one notebook or module: a line per test
    python3 -m cpgwalk.grade FOLDER              every .ipynb and .py in it: one CSV row per file

The functions a lesson asks for (its cells tagged "solution"), each tested wherever it is
defined:

    oscillator_derivative(x, s, feed, c)   eqs. 1-3 for one oscillator: x = (u_e, u_f, v_e, v_f),
                                           s = (s_e, s_f) the other oscillators' inhibition,
                                           feed = (feed_e, feed_f), c = {"tau", "tau_adapt",
                                           "beta", "w_ef", "u0"}; returns dx/dt (4 numbers)
    coupling_matrix(w_hk, w_kh, w_lr, w_rl)  Table II's W, W[i][j] into i from j, lh lk rh rk
    stretch_reflex(theta, theta0, k_h, k_k)  eqs. 4-5: (feed_e, feed_f), 4 numbers each
    settled_cycle(starts, periods, t_end, tolerance)  C2's measure: the first NO cycle from which
                                           every later period is within tolerance of the final

Each is compared with the package's at seeded random points; an answer that matches a known
mistake instead gets the message that teaches it; a function that calls the package's own answer
(cpgwalk.oscillator_derivative, the grader's references, ...) fails. Only the definitions of a
file are run (imports, functions, classes, and assignments that call nothing but numpy or math;
IPython's % and ! lines left out), not its other cells; in a folder each file is graded in a
python3 of its own. The grader is no sandbox: a student's function runs with the grader's rights. Exit status: 0 when
every test found passes, 1 when one fails, 2 for a file that cannot be read or holds none.
"""

import ast
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

import cpgwalk

TOLERANCE = 1e-9  # relative, of the largest component: the same equations in another order

# -- the references and the mistakes students make, each with what teaches it ----------------

CONSTANT_KEYS = ("tau", "tau_adapt", "beta", "w_ef", "u0")


def _oscillator(x, s, feed, c, drive_by_u=False, own_output=False, swapped=False,
                beta_sign=1.0, no_threshold=False):
    """eqs. 1-3 with one known mistake switched on (all off: the equations as the package has)."""
    ue, uf, ve, vf = x
    ye, yf = (ue, uf) if no_threshold else (max(ue, 0.0), max(uf, 0.0))
    tau, tau_a = (c["tau_adapt"], c["tau"]) if swapped else (c["tau"], c["tau_adapt"])
    pe, pf = (ye, yf) if own_output else (yf, ye)
    due = (-ue - beta_sign * c["beta"] * ve - c["w_ef"] * pe - s[0] - feed[0] + c["u0"]) / tau
    duf = (-uf - beta_sign * c["beta"] * vf - c["w_ef"] * pf - s[1] - feed[1] + c["u0"]) / tau
    de, df = (ue, uf) if drive_by_u else (ye, yf)
    return np.array([due, duf, (-ve + de) / tau_a, (-vf + df) / tau_a])


OSCILLATOR_MISTAKES = (
    (dict(drive_by_u=True),
     "eq. 2's adaptation is driven here by u, as the paper prints it; the package, like Matsuoka "
     "1985, drives it by the output y = max(0, u) (paper/ambiguities.md A3): use y"),
    (dict(own_output=True),
     "each neuron is inhibited by its partner's output: the extensor's eq. 1 has w_ef y_f"),
    (dict(swapped=True),
     "tau and tau' are swapped: tau divides eq. 1 (membrane), tau' eq. 2 (adaptation)"),
    (dict(beta_sign=-1.0), "the self-adaptation enters eq. 1 with a minus sign: -beta v"),
    (dict(no_threshold=True), "the output is y = max(0, u) (eq. 3), not u"),
)


def _package_oscillator(x, s, feed, c):
    p = cpgwalk.Params()
    for key in CONSTANT_KEYS:
        p.set("cpg." + key, float(c[key]))
    return cpgwalk.oscillator_derivative(p, x, s[0], s[1], feed[0], feed[1])


def _coupling(w_hk, w_kh, w_lr, w_rl):
    p = cpgwalk.Params()
    for key, value in (("w_hk", w_hk), ("w_kh", w_kh), ("w_lr", w_lr), ("w_rl", w_rl)):
        p.set("cpg." + key, float(value))
    return cpgwalk.PackageCpg(p).weights


def _feedback(theta, theta0, k_h, k_k, sign=1.0, no_theta0=False, one_gain=False):
    k = np.array([k_h, k_h if one_gain else k_k, k_h, k_h if one_gain else k_k])
    d = np.asarray(theta) - (0.0 if no_theta0 else np.asarray(theta0))
    return sign * k * d, -sign * k * d


FEEDBACK_MISTAKES = (
    (dict(sign=-1.0), "eq. 4 feeds +k (theta - theta0) into the extensor, eq. 5 -k (...) into the flexor"),
    (dict(no_theta0=True), "the reflex is driven by the angle's change from standing: theta - theta0"),
    (dict(one_gain=True), "the knees' reflex has its own gain k_k (eq. 5), the hips' k_h (eq. 4)"),
)


def _close(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape or not np.all(np.isfinite(a)):
        return False
    return bool(np.max(np.abs(a - b)) <= TOLERANCE * max(1.0, float(np.max(np.abs(b)))))


def _points(n=12, seed=1):
    """seeded test points: states, inhibitions, feeds and constants around Table II's"""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        c = {"tau": rng.uniform(0.05, 0.2), "tau_adapt": rng.uniform(0.1, 0.3),
             "beta": rng.uniform(1.0, 4.0), "w_ef": rng.uniform(1.0, 3.0), "u0": rng.uniform(1, 6)}
        yield (rng.uniform(-3, 3, 4), rng.uniform(-2, 2, 2), rng.uniform(-1, 1, 2), c)


# -- the tests: (passed, message) ---------------------------------------------------------------

def check_oscillator(f):
    """oscillator_derivative against the package's eqs. 1-3 (cpg/oscillator.hpp)"""
    for x, s, feed, c in _points():
        try:
            got = f(x.copy(), s.copy(), feed.copy(), dict(c))
        except Exception as e:  # the student's code: any failure is a result
            return False, f"oscillator_derivative raised {type(e).__name__}: {e}"
        if _close(got, _package_oscillator(x, s, feed, c)):
            continue
        for flags, lesson in OSCILLATOR_MISTAKES:
            if _close(got, _oscillator(x, s, feed, c, **flags)):
                return False, lesson
        return False, (f"at x = {np.round(x, 3).tolist()}, s = {np.round(s, 3).tolist()}, "
                       f"feed = {np.round(feed, 3).tolist()}, c = "
                       f"{ {k: round(v, 3) for k, v in c.items()} }: {np.asarray(got).tolist()}, "
                       f"expected {np.round(_package_oscillator(x, s, feed, c), 6).tolist()}")
    return True, "eqs. 1-3 as the package has them"


def check_coupling(f):
    """coupling_matrix against CpgNetwork's W (cpg/network.hpp)"""
    for w in ((1.0, 1.0, 2.0, 2.0), (0.5, 1.5, 2.0, 3.0), (0.3, 0.7, 1.1, 1.9)):
        try:
            got = np.asarray(f(*w), float)
        except Exception as e:
            return False, f"coupling_matrix raised {type(e).__name__}: {e}"
        ref = _coupling(*w)
        if _close(got, ref):
            continue
        if _close(got, ref.T):
            return False, "W[i][j] is the weight into oscillator i from j: the matrix is transposed"
        if got.shape == (4, 4) and (got[1, 3] or got[3, 1]):
            return False, "the knees are coupled only to their own hip (Fig. 4), not to each other"
        return False, f"with (w_hk, w_kh, w_lr, w_rl) = {w}: {got.tolist()}, expected {ref.tolist()}"
    return True, "Table II's coupling as the package has it"


def check_feedback(f):
    """stretch_reflex against eqs. 4-5 (cpg/network.hpp's calcStretchReflex)"""
    p = cpgwalk.Params()
    theta0 = cpgwalk.standing_angles(p)
    rng = np.random.default_rng(2)
    for _ in range(8):
        k_h, k_k = rng.uniform(1, 10, 2)
        p.set("feedback.k_h", float(k_h))
        p.set("feedback.k_k", float(k_k))
        theta = theta0 + rng.uniform(-0.5, 0.5, 4)
        try:
            got = f(theta.copy(), theta0.copy(), k_h, k_k)
            got = np.asarray(got[0], float), np.asarray(got[1], float)
        except Exception as e:
            return False, f"stretch_reflex raised {type(e).__name__}: {e}"
        ref = cpgwalk.stretch_reflex(p, theta)
        if _close(got[0], ref[0]) and _close(got[1], ref[1]):
            continue
        for flags, lesson in FEEDBACK_MISTAKES:
            m = _feedback(theta, theta0, k_h, k_k, **flags)
            if _close(got[0], m[0]) and _close(got[1], m[1]):
                return False, lesson
        return False, (f"at theta = {np.round(theta, 3).tolist()}, theta0 = "
                       f"{np.round(theta0, 3).tolist()}, k_h = {k_h:.3f}, k_k = {k_k:.3f}: "
                       f"{np.round(got[0], 4).tolist()} and {np.round(got[1], 4).tolist()}, "
                       f"expected {np.round(ref[0], 4).tolist()} and {np.round(ref[1], 4).tolist()}")
    return True, "eqs. 4-5 as the package has them"


def _period_series(rng):
    """made-up NO crossings that separate the wrong rules from the right one: a transient from a
    slower period, an outlier inside it, the final period's scatter below the tolerance"""
    final = rng.uniform(0.5, 0.9)
    n = int(rng.integers(12, 30))
    settle = int(rng.integers(0, n // 2))
    periods = final * (1 + rng.uniform(-0.008, 0.008, n))
    periods[:settle] = final * (1 + rng.uniform(0.03, 0.4, settle))  # the transient
    if settle > 2:
        periods[settle // 2] = final * (1 + rng.uniform(-0.005, 0.005))  # inside it: not settled
    return np.concatenate([[0.0], np.cumsum(periods)])


def check_settled(f):
    """settled_cycle against the package's C2 measure (gait/entrainment.hpp) on made-up cycles"""
    rng = np.random.default_rng(4)
    for _ in range(40):
        up = _period_series(rng)
        t_end = up[-1] + rng.uniform(0.0, 0.3)
        tolerance = float(rng.choice([0.01, 0.02, 0.05]))
        want = cpgwalk.settled_cycle(up, t_end, tolerance)
        starts, periods = up[:-1], np.diff(up)
        try:
            got = f(starts.copy(), periods.copy(), t_end, tolerance)
        except Exception as e:
            return False, f"settled_cycle raised {type(e).__name__}: {e}"
        if got is None or got != want:
            return False, (f"with tolerance {tolerance:g} over {len(periods)} cycles "
                           f"(periods {np.round(periods, 3).tolist()}): {got}, expected {want}: "
                           "the final period is the median of the cycles that start in the second "
                           "half, and every cycle from the answer on is within the tolerance of it "
                           "(relative); -1 when none")
    return True, "C2's settled cycle as the package measures it"


CHECKS = (("oscillator_derivative", check_oscillator), ("coupling_matrix", check_coupling),
          ("stretch_reflex", check_feedback), ("settled_cycle", check_settled))


# -- reading a student's file ---------------------------------------------------------------------

SAFE_CALLS = ("np", "numpy", "math")  # an assignment may call these (a table, a helper array)


def _is_definition_assignment(node):
    """`NAME = value` where the value calls nothing but numpy or math (a constant, a table, a
    lambda): no walk runs while grading, and no other object is changed"""
    if not isinstance(node, ast.Assign) or not all(isinstance(t, ast.Name) for t in node.targets):
        return False
    for n in _walk_outside_lambdas(node.value):
        if isinstance(n, ast.Call):
            root = n.func
            while isinstance(root, ast.Attribute):
                root = root.value
            if not (isinstance(root, ast.Name) and root.id in SAFE_CALLS):
                return False
    return True


def _walk_outside_lambdas(node):
    """ast.walk without entering a lambda's body (it runs only when called)"""
    todo = [node]
    while todo:
        n = todo.pop()
        yield n
        if not isinstance(n, ast.Lambda):
            todo.extend(ast.iter_child_nodes(n))


# what a graded function may not call: the package's answers
PACKAGE_ANSWERS = ("oscillator_derivative", "stretch_reflex", "weight_matrix", "PackageCpg",
                   "MatsuokaCpg", "settled_cycle", "_oscillator", "_coupling", "_feedback",
                   "_package_oscillator", "check_oscillator", "check_coupling", "check_feedback",
                   "check_settled")


def _uses_package(tree, name):
    """the package's answer a function `name` (or the file's imports) reaches for, or None"""
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("cpgwalk"):
            for alias in node.names:
                if alias.name in PACKAGE_ANSWERS or (node.module or "") == "cpgwalk.grade":
                    return f"{node.module}.{alias.name}"
        if isinstance(node, ast.FunctionDef) and node.name == name:
            for n in ast.walk(node):
                if isinstance(n, ast.Attribute) and n.attr in PACKAGE_ANSWERS:
                    return n.attr
    return None


def _code_cells(path, text):
    """[(where, source)] of a notebook's code cells (IPython's % and ! lines left out) or of a module"""
    if path.suffix != ".ipynb":
        return [(str(path), text)]
    try:
        cells = json.loads(text)["cells"]
        sources = ["".join(c.get("source", "")) for c in cells if c.get("cell_type") == "code"]
    except (json.JSONDecodeError, KeyError, TypeError, AttributeError) as e:
        raise ValueError(f"{path}: not a notebook ({type(e).__name__}: {e})")
    out = []
    for i, src in enumerate(sources):
        lines = [ln for ln in src.splitlines() if not ln.lstrip().startswith(("%", "!"))]
        out.append((f"{path}, code cell {i + 1}", "\n".join(lines)))
    return out


def read_definitions(path):
    """(namespace of the file's definitions, its syntax tree); ValueError naming the file"""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: not a regular file")
    body = []
    for where, src in _code_cells(path, path.read_text()):
        try:
            tree = ast.parse(src, where)
        except SyntaxError as e:
            raise ValueError(f"{where}, line {e.lineno}: syntax error: {e.msg}")
        keep = (ast.Import, ast.ImportFrom, ast.FunctionDef, ast.ClassDef)
        body += [n for n in tree.body if isinstance(n, keep) or _is_definition_assignment(n)]
    module = ast.Module(body=body, type_ignores=[])
    namespace = {"__name__": "student"}
    for node in body:  # one at a time: an assignment that needs a cell not run is left out
        try:
            exec(compile(ast.Module(body=[node], type_ignores=[]), str(path), "exec"), namespace)
        except Exception as e:
            if not isinstance(node, ast.Assign):
                raise ValueError(f"{path}, line {node.lineno}: its definitions do not run "
                                 f"({type(e).__name__}: {e})")
    return namespace, module


def grade_file(path):
    """{test name: (passed, message)} for every function of CHECKS the file defines"""
    ns, tree = read_definitions(path)
    out = {}
    for name, check in CHECKS:
        if not callable(ns.get(name)):
            continue
        used = _uses_package(tree, name)
        out[name] = ((False, f"uses the package's own {used}: write the equations yourself")
                     if used else check(ns[name]))
    return out


def _grade_in_own_process(path):
    """grade_file(path) in a python3 of its own: one student's code cannot change another's"""
    r = subprocess.run([sys.executable, "-m", "cpgwalk.grade", "--json", str(path)],
                       capture_output=True, text=True)
    if r.returncode == 2 or not r.stdout.strip():
        raise ValueError((r.stderr.strip().splitlines() or [f"{path}: the grader failed"])[-1])
    return {k: tuple(v) for k, v in json.loads(r.stdout).items()}


def _one_line(text):
    return " ".join(str(text).split())[:300]


def main(argv):
    as_json = argv[:1] == ["--json"]
    argv = argv[1:] if as_json else argv
    if len(argv) != 1:
        print("usage: python3 -m cpgwalk.grade NOTEBOOK.ipynb | MODULE.py | FOLDER", file=sys.stderr)
        return 2
    target = Path(argv[0])
    if target.is_dir():
        files = sorted(f for f in target.iterdir() if f.suffix in (".ipynb", ".py") and f.is_file())
        if not files:
            print(f"grade: {target}: no .ipynb or .py file", file=sys.stderr)
            return 2
        out = csv.writer(sys.stdout, lineterminator="\n")
        out.writerow(["file"] + [n for n, _ in CHECKS] + ["passed", "of", "messages"])
        status = 0
        for f in files:
            try:
                r = _grade_in_own_process(f)
            except Exception as e:
                out.writerow([f.name] + [""] * len(CHECKS) + ["", "", _one_line(e)])
                status = max(status, 2)
                continue
            cells = [("pass" if r[n][0] else "fail") if n in r else "" for n, _ in CHECKS]
            passed = sum(ok for ok, _ in r.values())
            notes = "; ".join(f"{n}: {_one_line(m)}" for n, (ok, m) in r.items() if not ok)
            if not r:
                notes = "defines none of " + ", ".join(n for n, _ in CHECKS)
            out.writerow([f.name] + cells + [passed, len(r), notes])
            if passed < len(r) or not r:
                status = max(status, 1)
        return status
    try:
        r = grade_file(target)
    except Exception as e:
        print(f"grade: {_one_line(e)}", file=sys.stderr)
        return 2
    if as_json:
        print(json.dumps(r))
        return 0
    if not r:
        print(f"grade: {target}: defines none of " + ", ".join(n for n, _ in CHECKS), file=sys.stderr)
        return 2
    for name, (ok, msg) in r.items():
        print(f"{'pass' if ok else 'FAIL'}  {name}: {_one_line(msg)}")
    return 0 if all(ok for ok, _ in r.values()) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
