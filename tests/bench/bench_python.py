"""The cost of a CPG written in Python (`make bench`): one walk with the package's C++ network,
the same network called from Python (PackageCpg), and eqs. 1-3 in numpy (MatsuokaCpg), each
timed in this one run; prints the walks' simulated seconds per wall second and their ratios."""

import sys
import time

import cpgwalk

DURATION = float(sys.argv[1]) if len(sys.argv) > 1 else 10.0


def rate(**kw):
    p = cpgwalk.Params()
    if "cpg" in kw:
        kw["cpg"] = kw["cpg"](p)
    t0 = time.perf_counter()
    w = cpgwalk.walk(p, DURATION, **kw)
    return w.t_end / (time.perf_counter() - t0)


cases = (("C++ network", {}), ("PackageCpg from Python", {"cpg": cpgwalk.PackageCpg}),
         ("MatsuokaCpg (numpy)", {"cpg": cpgwalk.MatsuokaCpg}))
rates = [(name, rate(**kw)) for name, kw in cases]
for name, r in rates:
    print(f"bench_python: {name:24} {r:6.2f} x real time, {rates[0][1] / r:5.2f} x the C++ walk's time")
