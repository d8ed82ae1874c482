"""cpgwalk: the seven-link biped of Feng, Chew, Hong, Zielinska (ICMA 2005) from Python.

The numbers come from the package's C++ library (the module ``cpgwalk._core``, the code the
``cpgwalk`` program links): a walk here and ``cpgwalk walk`` with the same parameters give the
same log, byte for byte.

    import cpgwalk
    p = cpgwalk.Params()                    # data/params/paper.toml
    p.set("cpg.u0", 4.5)                    # ValueError naming key, value and range
    cpg = cpgwalk.simulate_cpg(p, 5.0)      # {'columns': {...}, 'csv': ..., 'diverged_at': nan}
    w = cpgwalk.walk(p, duration=10.0)      # w.outcome, w.log["x"], w.gait["speed_mps"], ...
    w = cpgwalk.walk(p, 10.0, cpg=MyCpg())  # a CPG written in Python drives the robot

A CPG written in Python is an object with ``step(state, feed_e, feed_f, dt)`` returning the new
state (16 numbers: oscillator i of lh lk rh rk at 4 i + (u_e, u_f, v_e, v_f)); ``PackageCpg(p)``
is the package's own, ``MatsuokaCpg`` below the same equations in numpy.
"""

import numpy as np

from ._core import (  # noqa: F401
    PackageCpg,
    ParamError,
    Params,
    Walk,
    __version__,
    oscillator_derivative,
    settled_cycle,
    simulate_cpg,
    standing_angles,
    state_names,
    stretch_reflex,
    student_params,
    walk,
)

OSCILLATORS = ("lh", "lk", "rh", "rk")  # the order of every 4-vector


def weight_matrix(p):
    """W(i, j) of Table II, into oscillator i from j (cpg/network.hpp's rule)."""
    w = np.zeros((4, 4))
    w[0, 1] = w[2, 3] = p.get("cpg.w_hk")
    w[1, 0] = w[3, 2] = p.get("cpg.w_kh")
    w[0, 2] = p.get("cpg.w_lr")
    w[2, 0] = p.get("cpg.w_rl")
    return w


class MatsuokaCpg:
    """Eqs. 1-3 for the four oscillators in numpy, one classical Runge-Kutta step per call.

    The package's network written again in Python, line by line, to show the shape of a CPG the
    walk accepts; its walk's log is the package's within 1e-9 over 2 s (the sums are in another
    order).
    """

    def __init__(self, p):
        self.tau = p.get("cpg.tau")
        self.tau_adapt = p.get("cpg.tau_adapt")
        self.beta = p.get("cpg.beta")
        self.w_ef = p.get("cpg.w_ef")
        self.u0 = p.get("cpg.u0")
        self.by_output = p.get("cpg.adaptation_input") == "y"
        self.w = weight_matrix(p)

    def derivative(self, x, feed_e, feed_f):
        x = x.reshape(4, 4)  # rows: oscillators; columns: u_e, u_f, v_e, v_f
        ue, uf, ve, vf = x.T
        ye, yf = np.maximum(ue, 0.0), np.maximum(uf, 0.0)
        s_e, s_f = self.w @ ye, self.w @ yf  # eq. 1's sum, extensors from extensors
        due = (-ue - self.beta * ve - self.w_ef * yf - s_e - feed_e + self.u0) / self.tau
        duf = (-uf - self.beta * vf - self.w_ef * ye - s_f - feed_f + self.u0) / self.tau
        drive_e, drive_f = (ye, yf) if self.by_output else (ue, uf)
        dve = (-ve + drive_e) / self.tau_adapt
        dvf = (-vf + drive_f) / self.tau_adapt
        return np.stack([due, duf, dve, dvf], axis=1).reshape(16)

    def step(self, x, feed_e, feed_f, dt):
        k1 = self.derivative(x, feed_e, feed_f)
        k2 = self.derivative(x + 0.5 * dt * k1, feed_e, feed_f)
        k3 = self.derivative(x + 0.5 * dt * k2, feed_e, feed_f)
        k4 = self.derivative(x + dt * k3, feed_e, feed_f)
        return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def zero_crossings(t, y):
    """The upward zero crossings of y(t), linearly interpolated [s] (util/crossing.hpp's rule)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    k = np.nonzero((y[:-1] < 0.0) & (y[1:] >= 0.0))[0]
    return t[k] + (t[k + 1] - t[k]) * (0.0 - y[k]) / (y[k + 1] - y[k])
