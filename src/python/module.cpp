// The Python module `cpgwalk._core`: the package's C++ library (the same code `cpgwalk` links)
// seen from Python. python/cpgwalk/__init__.py re-exports it with the pure-Python helpers.
//
//   Params()               the package's parameters (data/params/paper.toml, embedded)
//   Params.load(path)      a parameter file on top of them
//   p.set(key, value)      one key, validated as `--set key=value` (ValueError: key, value, range)
//   p.get(key), p.keys(), p.to_toml()
//   simulate_cpg(p, duration, stepper="rk4", single=False)   the CPG alone (`cpgwalk cpg`)
//   walk(p, duration=None, cpg=None, feedback=True)           the walking robot (`cpgwalk walk`)
//   PackageCpg(p)          the package's network: step(state, feed_e, feed_f, dt) -> new state
//   oscillator_derivative, stretch_reflex, standing_angles, state_names: the equations' parts,
//                          for the lessons' checks (python/cpgwalk/grade.py)
//
// A CPG written in Python (`walk(p, cpg=obj)`) is any object with obj.step(state, feed_e,
// feed_f, dt) returning the new state: 16 numbers, oscillator i (lh lk rh rk) at 4 i + (u_e,
// u_f, v_e, v_f), as CpgNetwork::State. The walk calls it sim.ts / sim.cpg_dt times per
// sample, with the stretch reflex of eqs. 4-5 held. A step that raises, returns another shape or
// a non-finite number ends the walk as a result (outcome "diverged", the reason naming the
// sample and the cause), never the interpreter.

#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/cpg_table.hpp"
#include "control/controllers.hpp"
#include "cpg/network.hpp"
#include "cpgwalk/version.hpp"
#include "exercise/students.hpp"
#include "gait/criteria.hpp"
#include "gait/entrainment.hpp"
#include "gait/measures.hpp"
#include "gait/walk_result.hpp"
#include "params/params.hpp"
#include "report/claims.hpp"

namespace py = pybind11;
using namespace cpgwalk;

namespace {

// a table's columns as a dict of 1-D float arrays, in the table's order
py::dict calcColumns(const CsvTable& table) {
  py::dict d;
  const size_t nc = table.columns().size(), nr = table.rows();
  const std::vector<double>& v = table.getValues();
  for (size_t c = 0; c < nc; ++c) {
    py::array_t<double> a(nr);
    double* out = a.mutable_data();
    for (size_t r = 0; r < nr; ++r) out[r] = v[r * nc + c];
    d[py::str(table.columns()[c])] = a;
  }
  return d;
}

// `value` as the TOML text of --set: Python's bool, int, float or str
// the first line of a message (pybind's error text ends with the Python traceback)
std::string calcFirstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

// `value` as the TOML text of --set: a Python or numpy bool, integer, real or str
std::string calcTomlValue(const std::string& key, const py::handle& value) {
  const std::string shown = calcFirstLine(py::repr(value).cast<std::string>()).substr(0, 80);
  if (py::isinstance<py::bool_>(value) ||
      py::isinstance(value, py::module_::import("numpy").attr("bool_")))
    return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) {
    // a TOML basic string: quotes and backslashes escaped, control characters refused
    std::string out = "\"";
    for (char c : value.cast<std::string>()) {
      if (static_cast<unsigned char>(c) < 0x20)
        throw ParamError(key + ": a word without control characters, not " + shown);
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  if (PyIndex_Check(value.ptr()))  // int, numpy integers
    return py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>();
  if (PyFloat_Check(value.ptr()) || PyNumber_Check(value.ptr())) {  // float, numpy reals
    double x;
    try {
      x = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
    } catch (py::error_already_set&) {
      throw py::type_error(key + ": a parameter is a bool, integer, real or str, not " + shown);
    }
    if (!std::isfinite(x)) throw ParamError(key + ": a parameter is a finite number, not " + shown);
    return py::repr(py::float_(x)).cast<std::string>();
  }
  throw py::type_error(key + ": a parameter is a bool, integer, real or str, not " + shown);
}

// a duration argument [s]: a real number in [lo, hi], named in the error
double calcDuration(const py::handle& value, double lo, double hi) {
  if (py::isinstance<py::bool_>(value) || !PyNumber_Check(value.ptr()) ||
      py::isinstance<py::str>(value))
    throw py::type_error("duration: a number of seconds, not " +
                         calcFirstLine(py::repr(value).cast<std::string>()).substr(0, 80));
  const double d = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  if (!(d >= lo && d <= hi))
    throw ParamError(fmt::format("duration = {}: in [{}, {}] s", d, lo, hi));
  return d;
}

// a True or False argument (None or another object is refused, not read as false)
bool calcFlag(const py::handle& value, const char* name) {
  if (!py::isinstance<py::bool_>(value))
    throw py::type_error(std::string(name) + ": True or False, not " +
                         calcFirstLine(py::repr(value).cast<std::string>()).substr(0, 80));
  return value.cast<bool>();
}

// `n` numbers of a one-dimensional real array (a list, a tuple, a numpy array); throws
// py::value_error naming `what`
std::vector<double> calcReals(const py::handle& h, size_t n, const std::string& what) {
  const py::object np = py::module_::import("numpy");
  py::array a;
  try {
    a = np.attr("asarray")(h);
  } catch (py::error_already_set& e) {
    throw py::value_error(what + ": not an array (" + calcFirstLine(e.what()) + ")");
  }
  const char kind = a.dtype().kind();
  if (a.ndim() != 1 || size_t(a.size()) != n || (kind != 'f' && kind != 'i' && kind != 'u'))
    throw py::value_error(
        fmt::format("{}: {} real numbers in one dimension, not {}", what, n,
                    calcFirstLine(py::repr(h).cast<std::string>()).substr(0, 80)));
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  return std::vector<double>(d.data(), d.data() + n);
}

std::array<double, 4> calcFour(const py::handle& h, const std::string& what) {
  const std::vector<double> v = calcReals(h, 4, what);
  return {v[0], v[1], v[2], v[3]};
}

py::array_t<double> makeArray(const double* x, size_t n) {
  py::array_t<double> a(n);
  std::copy(x, x + n, a.mutable_data());
  return a;
}

// a Python object's step as the walk's CpgStep (cpg/network.hpp): every failure a CpgStepError
CpgStep makePythonStep(py::object cpg) {
  py::object step = cpg.attr("step");
  return [step](CpgNetwork::State& x, const Feed& feed, double dt) {
    constexpr size_t n = std::tuple_size<CpgNetwork::State>::value;
    std::vector<double> next;
    try {
      const py::object result = step(makeArray(x.data(), n), makeArray(feed.e.data(), 4),
                                     makeArray(feed.f.data(), 4), dt);
      next = calcReals(result, n, "step returned");
    } catch (py::error_already_set& e) {
      // Ctrl-C and sys.exit stop the walk and reach the caller; every other error ends it
      if (e.matches(PyExc_KeyboardInterrupt) || e.matches(PyExc_SystemExit)) throw;
      throw CpgStepError("step raised " + calcFirstLine(e.what()));
    } catch (const py::value_error& e) {
      throw CpgStepError(calcFirstLine(e.what()));
    }
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(next[i]))
        throw CpgStepError(fmt::format("step returned a non-finite {} ({})",
                                       CpgNetwork::getStateName(int(i)), next[i]));
      x[i] = next[i];
    }
  };
}

// a judged walk as Python sees it
struct PyWalk {
  WalkResult r;
  Params p;
};

py::dict calcVerdictDict(const WalkVerdict& v) {
  py::dict d;
  d["walks"] = v.walks();
  d["failed"] = v.failed();
  py::list checks;
  for (const CriterionCheck& c : v.checks) {
    py::dict k;
    k["name"] = c.name;
    k["measured"] = c.measured;
    k["threshold"] = c.threshold;
    k["pass"] = c.pass;
    k["text"] = c.text;
    checks.append(k);
  }
  d["checks"] = checks;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "cpgwalk: the biped of Feng, Chew, Hong, Zielinska (ICMA 2005) in Simbody";
  m.attr("__version__") = kVersion;
  py::register_exception<ParamError>(m, "ParamError", PyExc_ValueError);

  py::class_<Params>(m, "Params", "the parameters (SI units inside, the file's units here)")
      .def(py::init([] { return defaultParams(); }), "the package's data/params/paper.toml")
      .def_static(
          "load",
          [](const py::object& path) {
            return loadParams(py::module_::import("os").attr("fspath")(path).cast<std::string>());
          },
          py::arg("path"), "a parameter file on top of the package's")
      .def(
          "set",
          [](Params& p, const std::string& key, const py::handle& value) {
            Params q = p;  // p unchanged when the value is refused
            applyOverrides(q, {key + "=" + calcTomlValue(key, value)});
            p = q;
          },
          py::arg("key"), py::arg("value"), "one key, validated as --set key=value")
      .def(
          "get",
          [](const Params& p, const std::string& key) {
            const py::object table =
                py::module_::import("tomllib").attr("loads")("v = " + getParamText(p, key));
            return py::object(table["v"]);
          },
          py::arg("key"), "the value of a key in the file's units")
      .def_static("keys", &getParamKeys, "every key, in the file's order")
      .def("to_toml",
           [](const Params& p) { return formatParams(p, "cpgwalk " + std::string(kVersion)); })
      .def("__copy__", [](const Params& p) { return Params(p); })
      .def("__deepcopy__", [](const Params& p, const py::dict&) { return Params(p); })
      .def("copy", [](const Params& p) { return Params(p); });

  m.def(
      "simulate_cpg",
      [](const Params& p, const py::handle& duration_s, const std::string& stepper,
         const py::handle& single_flag) {
        const double duration = calcDuration(duration_s, 1e-3, 3600.0);  // as cpgwalk cpg
        const bool single = calcFlag(single_flag, "single");
        if (stepper != "rk4" && stepper != "dopri5")
          throw ParamError("stepper = " + stepper + ": one of rk4, dopri5");
        const CpgParams cp = single ? isolateOscillators(p.cpg) : p.cpg;
        CpgTrace trace;
        {
          py::gil_scoped_release free;
          trace = simulateCpg(cp, duration, p.sim.cpg_dt, p.sim.log_every,
                              stepper == "rk4" ? Stepper::kRk4 : Stepper::kDopri5);
        }
        const CsvTable table = calcCpgTable(trace, single);
        py::dict out;
        out["columns"] = calcColumns(table);
        out["csv"] = table.str();
        out["diverged_at"] = trace.diverged_at;
        return out;
      },
      py::arg("params"), py::arg("duration"), py::arg("stepper") = "rk4", py::arg("single") = false,
      "the CPG alone, as `cpgwalk cpg --out`: {'columns', 'csv', 'diverged_at'}");

  py::class_<PyWalk>(m, "Walk", "a walk, judged by the package's one rule (judgeWalk)")
      .def_property_readonly("outcome", [](const PyWalk& w) { return outcomeName(w.r.outcome); })
      .def_property_readonly("t_end", [](const PyWalk& w) { return w.r.t_end; })
      .def_property_readonly("reason", [](const PyWalk& w) { return w.r.reason; })
      .def_property_readonly(
          "log", [](const PyWalk& w) { return calcColumns(w.r.log); },
          "the log's columns (README's walk log), every sim.log_every")
      .def(
          "log_csv", [](const PyWalk& w) { return w.r.log.str(); }, "the log as `walk --out`")
      .def(
          "summary_json", [](const PyWalk& w) { return w.r.summaryJson(); },
          "the summary as `walk --summary` writes it")
      .def_property_readonly(
          "gait",
          [](const PyWalk& w) {
            py::dict d;
            const MeasureInput in{w.r.gait, w.r.t_end, w.r.outcome == Outcome::kCompleted};
            for (const WalkMeasure& k : getWalkMeasures()) d[k.name] = k.get(in);
            return d;
          },
          "every gait measure (gait/measures.hpp), by name")
      .def_property_readonly(
          "verdict", [](const PyWalk& w) { return calcVerdictDict(w.r.verdict); },
          "the planted-walk criteria (C1p's)")
      .def_property_readonly(
          "paper_verdict",
          [](const PyWalk& w) {
            return calcVerdictDict(
                calcPaperWalkVerdict(w.r.gait, w.r.outcome == Outcome::kCompleted, w.p.criteria));
          },
          "'walks continuously' as the paper says it (C1's)")
      .def_property_readonly(
          "entrainment",
          [](const PyWalk& w) {
            const Entrainment e = calcEntrainment(w.r.no_up_crossings, w.r.gait, w.r.t_end,
                                                  calcEntrainmentOptions(w.p));
            py::dict d;
            d["no_period_s"] = e.no_period;
            d["no_cycle"] = e.no_cycle;
            d["no_step"] = e.no_step;
            d["phase_step"] = e.phase_step;
            d["stride_period_s"] = e.stride_period;
            d["stride_step"] = e.stride_step;
            d["locked"] = e.locked;
            d["no_starts_s"] = e.no_starts;
            d["no_periods_s"] = e.no_periods;
            d["phases"] = e.phases;
            d["entrained_as_paper"] = isEntrainedAsPaper(e);
            d["by_step"] = kEntrainedByStep;
            return d;
          },
          "C2's measure: the CPG's entrainment to the gait, on every sample");

  m.def(
      "walk",
      [](const Params& p, py::object duration, py::object cpg, const py::handle& feedback_flag) {
        WalkOptions o(p);
        const bool feedback = calcFlag(feedback_flag, "feedback");
        if (!duration.is_none()) {
          o.duration = calcDuration(duration, 1e-3, 3600.0);  // as cpgwalk walk
        }
        o.feedback = feedback;
        PyWalk w{WalkResult{}, p};
        if (!cpg.is_none()) {
          if (!py::hasattr(cpg, "step"))
            throw py::type_error("cpg: an object with step(state, feed_e, feed_f, dt)");
          o.cpg_step = makePythonStep(cpg);
          w.r = runWalk(p, o);  // the step needs the interpreter: the GIL stays held
        } else {
          py::gil_scoped_release free;
          w.r = runWalk(p, o);
        }
        return w;
      },
      py::arg("params"), py::arg("duration") = py::none(), py::arg("cpg") = py::none(),
      py::arg("feedback") = true,
      "the walk of `cpgwalk walk` (duration: the parameters' sim.duration when None)");

  py::class_<CpgNetwork>(m, "PackageCpg", "the package's four-oscillator network (Table II)")
      .def(py::init([](const Params& p) { return CpgNetwork(p.cpg); }), py::arg("params"))
      .def("initial_state",
           [](const CpgNetwork& n) {
             const CpgNetwork::State x = n.initialState();
             return makeArray(x.data(), x.size());
           })
      .def(
          "step",
          [](const CpgNetwork& n, const py::handle& state, const py::handle& feed_e,
             const py::handle& feed_f, double dt) {
            CpgNetwork::State x;
            const std::vector<double> v = calcReals(state, x.size(), "state");
            std::copy(v.begin(), v.end(), x.begin());
            if (!(std::isfinite(dt) && dt > 0))
              throw py::value_error(fmt::format("dt = {}: a step > 0 s", dt));
            const Feed f{calcFour(feed_e, "feed_e"), calcFour(feed_f, "feed_f")};
            n.step(x, f, dt);
            return makeArray(x.data(), x.size());
          },
          py::arg("state"), py::arg("feed_e"), py::arg("feed_f"), py::arg("dt"),
          "one RK4 step of eqs. 1-3 with the feed held: the new state")
      .def_property_readonly(
          "weights",
          [](const CpgNetwork& n) {
            py::array_t<double> a({4, 4});
            for (int i = 0; i < 4; ++i)
              for (int j = 0; j < 4; ++j) a.mutable_at(i, j) = n.weights()(i, j);
            return a;
          },
          "W(i, j): inhibition into oscillator i from j, lh lk rh rk");

  m.def(
      "state_names",
      [] {
        std::vector<std::string> names;
        for (size_t i = 0; i < std::tuple_size<CpgNetwork::State>::value; ++i)
          names.push_back(CpgNetwork::getStateName(int(i)));
        return names;
      },
      "the 16 names of a CPG state, in order");
  m.def(
      "student_params",
      [](int exercise, const std::string& student) {
        const StudentExercise se = calcStudentExercise(exercise, student, defaultParams());
        return py::make_tuple(se.params, se.sets);
      },
      py::arg("exercise"), py::arg("student"),
      "(Params, sets): a student's own set of exercise N (as `cpgwalk exercise N --student`)");
  m.def(
      "settled_cycle",
      [](const py::handle& no_up, double t_end, double tolerance) {
        std::vector<double> up;
        for (const py::handle& x : py::iter(no_up)) up.push_back(x.cast<double>());
        EntrainmentOptions o;
        o.period_tolerance = tolerance;
        o.phase_tolerance = 0.02;
        return calcEntrainment(up, GaitSummary{}, t_end, o).no_cycle;
      },
      py::arg("no_up_crossings"), py::arg("t_end"), py::arg("tolerance"),
      "C2's settled NO cycle (gait/entrainment.hpp) of upward crossings at these times [s]: the "
      "first cycle from which every period is within tolerance of the final one (-1: none)");
  m.def(
      "standing_angles",
      [](const Params& p) {
        const std::array<double, 4> a = calcStandingAngles(p.init);
        return makeArray(a.data(), 4);
      },
      py::arg("params"), "theta0 of eqs. 4-5: the standing hip and knee pitch, lh lk rh rk [rad]");
  m.def(
      "oscillator_derivative",
      [](const Params& p, const py::handle& x, double s_e, double s_f, double feed_e,
         double feed_f) {
        const std::array<double, 4> xs = calcFour(x, "x: u_e, u_f, v_e, v_f");
        std::array<double, 4> d;
        calcOscillatorDerivative(p.cpg, xs.data(), s_e, s_f, feed_e, feed_f, d.data());
        return makeArray(d.data(), 4);
      },
      py::arg("params"), py::arg("x"), py::arg("s_e"), py::arg("s_f"), py::arg("feed_e"),
      py::arg("feed_f"),
      "eqs. 1-3 for one oscillator (cpg/oscillator.hpp): d(u_e, u_f, v_e, v_f)/dt");
  m.def(
      "stretch_reflex",
      [](const Params& p, const py::handle& theta) {
        const Feed f =
            calcStretchReflex(p.feedback, calcFour(theta, "theta"), calcStandingAngles(p.init));
        return py::make_tuple(makeArray(f.e.data(), 4), makeArray(f.f.data(), 4));
      },
      py::arg("params"), py::arg("theta"),
      "eqs. 4-5: (feed_e, feed_f) of the hip and knee angles lh lk rh rk [rad]");
}
