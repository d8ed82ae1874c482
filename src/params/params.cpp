#include "params/params.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace cpgwalk {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// builder for the spec table, so that each key is one readable line
struct SpecList {
  std::vector<ParamSpec> specs;

  // a new entry with the fields every kind has
  ParamSpec& add(std::string key, ParamSpec::Kind kind, std::string note) {
    ParamSpec s;
    s.key = std::move(key);
    s.kind = kind;
    s.note = std::move(note);
    specs.push_back(std::move(s));
    return specs.back();
  }
  ParamSpec& real(std::string key, double& field, double lo, double hi, std::string unit,
                  std::string note, bool lo_open = false, double scale = 1.0) {
    ParamSpec& s = add(std::move(key), ParamSpec::Kind::kReal, std::move(note));
    s.real = &field;
    s.lo = lo;
    s.hi = hi;
    s.lo_open = lo_open;
    s.unit = std::move(unit);
    s.scale = scale;
    return s;
  }
  // strictly positive quantity (masses, lengths, time constants, inertias)
  ParamSpec& positive(std::string key, double& field, double hi, std::string unit,
                      std::string note) {
    return real(std::move(key), field, 0.0, hi, std::move(unit), std::move(note), true);
  }
  ParamSpec& integer(std::string key, int& field, int lo, int hi, std::string note) {
    ParamSpec& s = add(std::move(key), ParamSpec::Kind::kInteger, std::move(note));
    s.integer = &field;
    s.lo = lo;
    s.hi = hi;
    return s;
  }
  ParamSpec& boolean(std::string key, bool& field, std::string note) {
    ParamSpec& s = add(std::move(key), ParamSpec::Kind::kBoolean, std::move(note));
    s.boolean = &field;
    return s;
  }
  template <class Enum>
  ParamSpec& choice(std::string key, Enum& field, std::vector<std::string> names,
                    std::string note) {
    ParamSpec& s = add(std::move(key), ParamSpec::Kind::kChoice, std::move(note));
    s.choices = std::move(names);
    s.get_choice = [&field] { return static_cast<int>(field); };
    s.set_choice = [&field](int i) { field = static_cast<Enum>(i); };
    return s;
  }
  void link(const std::string& name, LinkParams& l) {
    const std::string s = "body." + name;
    positive(s + "_mass", l.mass, 100.0, "kg", "Table I");
    positive(s + "_length", l.length, 10.0, "m", "Table I");
    positive(s + "_ixx", l.inertia[0], 100.0, "kg m^2", "Table I, about the centre of mass");
    positive(s + "_iyy", l.inertia[1], 100.0, "kg m^2", "Table I, about the centre of mass");
    positive(s + "_izz", l.inertia[2], 100.0, "kg m^2", "Table I, about the centre of mass");
  }
};

std::string formatReal(double v, double scale) {
  const double x = v / scale;
  if (scale != 1.0) return fmt::format("{:.15g}", x);
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string rangeText(const ParamSpec& s) {
  switch (s.kind) {
    case ParamSpec::Kind::kReal:
    case ParamSpec::Kind::kInteger:
      return fmt::format("a number in {}{}, {}]{}", s.lo_open ? "(" : "[", formatReal(s.lo, 1.0),
                         formatReal(s.hi, 1.0), s.unit.empty() ? "" : " " + s.unit);
    case ParamSpec::Kind::kBoolean:
      return "true or false";
    case ParamSpec::Kind::kChoice: {
      std::string out = "one of";
      for (const auto& c : s.choices) out += " \"" + c + "\"";
      return out;
    }
  }
  return "";
}

std::string valueText(const ParamSpec& s) {
  switch (s.kind) {
    case ParamSpec::Kind::kReal:
      return formatReal(*s.real, s.scale);
    case ParamSpec::Kind::kInteger:
      return std::to_string(*s.integer);
    case ParamSpec::Kind::kBoolean:
      return *s.boolean ? "true" : "false";
    case ParamSpec::Kind::kChoice:
      return "\"" + s.choices.at(s.get_choice()) + "\"";
  }
  return "";
}

// checks a value in file units against the spec; empty string when fine
std::string checkReal(const ParamSpec& s, double x) {
  if (!std::isfinite(x)) return "must be a finite number, " + rangeText(s);
  const bool below = s.lo_open ? !(x > s.lo) : x < s.lo;
  if (below || x > s.hi) return "must be " + rangeText(s);
  return "";
}

ParamSpec* findSpec(std::vector<ParamSpec>& specs, const std::string& key) {
  for (auto& s : specs)
    if (s.key == key) return &s;
  return nullptr;
}

std::string knownKeysOf(const std::vector<ParamSpec>& specs, const std::string& section) {
  std::string out;
  for (const auto& s : specs) {
    if (s.key.compare(0, section.size() + 1, section + ".") != 0) continue;
    out += (out.empty() ? "" : ", ") + s.key.substr(section.size() + 1);
  }
  return out;
}

std::string sectionsOf(const std::vector<ParamSpec>& specs) {
  std::string out, last;
  for (const auto& s : specs) {
    const std::string sec = s.key.substr(0, s.key.find('.'));
    if (sec == last) continue;
    out += (out.empty() ? "" : ", ") + sec;
    last = sec;
  }
  return out;
}

std::string unknownKeyMessage(const std::vector<ParamSpec>& specs, const std::string& key) {
  const auto dot = key.find('.');
  const std::string sec = key.substr(0, dot);
  const std::string known = knownKeysOf(specs, sec);
  if (dot == std::string::npos || known.empty())
    return fmt::format("unknown key '{}' (sections: {})", key, sectionsOf(specs));
  return fmt::format("unknown key '{}' (keys of [{}]: {})", key, sec, known);
}

// sets one spec from a TOML node; returns an error text or ""
std::string setFromNode(ParamSpec& s, const toml::node& node) {
  const std::string shown = [&] {
    std::ostringstream os;
    node.visit([&os](auto&& n) { os << n; });
    return os.str();
  }();
  switch (s.kind) {
    case ParamSpec::Kind::kReal: {
      double x;
      if (auto i = node.as_integer()) {
        x = static_cast<double>(i->get());
      } else if (auto f = node.as_floating_point()) {
        x = f->get();
      } else {
        return fmt::format("{} = {}: wrong type, must be {}", s.key, shown, rangeText(s));
      }
      if (auto e = checkReal(s, x); !e.empty()) return fmt::format("{} = {}: {}", s.key, shown, e);
      *s.real = x * s.scale;
      return "";
    }
    case ParamSpec::Kind::kInteger: {
      auto i = node.as_integer();
      if (!i) return fmt::format("{} = {}: wrong type, must be an integer", s.key, shown);
      if (auto e = checkReal(s, double(i->get())); !e.empty())
        return fmt::format("{} = {}: {}", s.key, shown, e);
      *s.integer = static_cast<int>(i->get());
      return "";
    }
    case ParamSpec::Kind::kBoolean: {
      auto b = node.as_boolean();
      if (!b) return fmt::format("{} = {}: wrong type, must be true or false", s.key, shown);
      *s.boolean = b->get();
      return "";
    }
    case ParamSpec::Kind::kChoice: {
      auto str = node.as_string();
      if (str)
        for (size_t i = 0; i < s.choices.size(); ++i)
          if (s.choices[i] == str->get()) {
            s.set_choice(static_cast<int>(i));
            return "";
          }
      return fmt::format("{} = {}: must be {}", s.key, shown, rangeText(s));
    }
  }
  return "";
}

// sets one spec from the text of a --set override; returns an error text or ""
std::string setFromText(ParamSpec& s, const std::string& text) {
  switch (s.kind) {
    case ParamSpec::Kind::kReal:
    case ParamSpec::Kind::kInteger: {
      char* end = nullptr;
      const double x = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size())
        return fmt::format("'{}' is not a number, must be {}", text, rangeText(s));
      if (auto e = checkReal(s, x); !e.empty()) return e;
      if (s.kind == ParamSpec::Kind::kInteger) {
        if (x != std::floor(x)) return "must be an integer";
        *s.integer = static_cast<int>(x);
      } else {
        *s.real = x * s.scale;
      }
      return "";
    }
    case ParamSpec::Kind::kBoolean:
      if (text == "true" || text == "false") {
        *s.boolean = text == "true";
        return "";
      }
      return "must be true or false";
    case ParamSpec::Kind::kChoice: {
      std::string t = text;
      if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
      for (size_t i = 0; i < s.choices.size(); ++i)
        if (s.choices[i] == t) {
          s.set_choice(static_cast<int>(i));
          return "";
        }
      return "must be " + rangeText(s);
    }
  }
  return "";
}

}  // namespace

std::vector<ParamSpec> describeParams(Params& p) {
  SpecList l;
  auto& c = p.cpg;
  l.positive("cpg.u0", c.u0, 100.0, "", "Table II: excitive tonic input");
  l.real("cpg.beta", c.beta, 0.0, 100.0, "", "Table II: self-adaptation rate");
  l.positive("cpg.tau", c.tau, 10.0, "s", "Table II: membrane time constant (reading: 0.10)");
  l.positive("cpg.tau_adapt", c.tau_adapt, 10.0, "s",
             "Table II: self-adaptation time constant (reading: 0.15)");
  l.real("cpg.w_ef", c.w_ef, 0.0, 20.0, "", "Table II: inhibition within an NO");
  l.real("cpg.w_hk", c.w_hk, 0.0, 20.0, "", "Table II: into hip NO from knee NO");
  l.real("cpg.w_kh", c.w_kh, 0.0, 20.0, "", "Table II: into knee NO from hip NO");
  l.real("cpg.w_lr", c.w_lr, 0.0, 20.0, "", "Table II: into left hip NO from right hip NO");
  l.real("cpg.w_rl", c.w_rl, 0.0, 20.0, "", "Table II: into right hip NO from left hip NO");
  l.choice("cpg.adaptation_input", c.adaptation_input, {"y", "u"},
           "eq. 2: y (Matsuoka 1985, chosen) or u (as printed)");
  for (int i = 0; i < 4; ++i) {
    const std::string n = kOscNames[i];
    l.real("cpg.init_ue_" + n, c.init_ue[i], -100.0, 100.0, "", "chosen: initial u_e");
    l.real("cpg.init_uf_" + n, c.init_uf[i], -100.0, 100.0, "", "chosen: initial u_f");
  }

  l.real("feedback.k_h", p.feedback.k_h, 0.0, 100.0, "1/rad", "eq. 4: chosen, not in the paper");
  l.real("feedback.k_k", p.feedback.k_k, 0.0, 100.0, "1/rad", "eq. 5: chosen, not in the paper");

  auto& t = p.torque;
  l.real("torque.kp_h", t.kp_h, 0.0, 1e4, "N m/rad", "eq. 6, Sec. III-B");
  l.real("torque.kd_h", t.kd_h, 0.0, 1e3, "N m s/rad", "eq. 6, Sec. III-B");
  l.real("torque.kp_k", t.kp_k, 0.0, 1e4, "N m/rad", "eq. 7, Sec. III-B");
  l.real("torque.kd_k", t.kd_k, 0.0, 1e3, "N m s/rad", "eq. 7, Sec. III-B");
  l.positive("torque.output_scale", t.output_scale, 10.0, "rad",
             "eqs. 8-9: reference per unit NO output; 1 = as printed");
  l.positive("torque.knee_scale_ratio", t.knee_scale_ratio, 10.0, "",
             "A7: the knees' output scale over the hips'; 1 = one scale for all");
  l.positive("torque.gain_scale", t.gain_scale, 10.0, "",
             "A13: the printed kp_h, kd_h, kp_k, kd_k times this; 1 = as printed");
  l.boolean("torque.knee_from_hip", t.knee_from_hip,
            "eq. 7 as printed (hip terms drive the knee): false = the knee reading, A2");

  auto& a = p.ankle;
  l.real("ankle.kp1", a.kp1, 0.0, 1e4, "N m/rad", "eq. 10: chosen, not in the paper");
  l.real("ankle.kd", a.kd, 0.0, 1e3, "N m s/rad", "eq. 10: chosen, not in the paper");
  l.real("ankle.kp2", a.kp2, 0.0, 1e4, "N m/rad", "eq. 10: chosen, not in the paper");
  l.real("ankle.kd2", a.kd2, 0.0, 1e3, "N m s/rad", "eq. 10: chosen, not in the paper");
  l.real("ankle.contact_force", a.contact_force, 0.0, 1e3, "N",
         "chosen: normal force above which a foot supports");
  l.choice("ankle.posture_axis", a.axis, {"pitch", "roll"},
           "A4: eq. 10 on the ankle pitch (chosen) or roll (Sec. III-C's text)");

  auto& la = p.lateral;
  l.real("lateral.kp_hip", la.kp_hip, 0.0, 1e4, "N m/rad", "Sec. III-A: chosen");
  l.real("lateral.kd_hip", la.kd_hip, 0.0, 1e3, "N m s/rad", "Sec. III-A: chosen");
  l.real("lateral.kp_ankle", la.kp_ankle, 0.0, 1e4, "N m/rad", "Sec. III-A: chosen");
  l.real("lateral.kd_ankle", la.kd_ankle, 0.0, 1e3, "N m s/rad", "Sec. III-A: chosen");
  l.real("lateral.kp_trunk_roll", la.kp_trunk_roll, 0.0, 1e4, "N m/rad",
         "chosen: not in the paper");
  l.real("lateral.kd_trunk_roll", la.kd_trunk_roll, 0.0, 1e3, "N m s/rad",
         "chosen: not in the paper");

  auto& lim = p.limits;
  l.real("limits.hip_deg", lim.hip, 0.0, 180.0, "deg", "Sec. III-E", true, kDeg);
  l.real("limits.knee_deg", lim.knee, 0.0, 180.0, "deg", "Sec. III-E", true, kDeg);
  l.choice("limits.mode", lim.mode, {"reference", "stop", "both", "off"}, "chosen");
  l.real("limits.stop_stiffness", lim.stop_stiffness, 0.0, 1e5, "N m/rad", "chosen");
  l.real("limits.stop_damping", lim.stop_damping, 0.0, 1e3, "N m s/rad", "chosen");

  auto& b = p.body;
  l.link("trunk", b.trunk);
  l.link("thigh", b.thigh);
  l.link("shank", b.shank);
  l.link("foot", b.foot);
  l.positive("body.hip_width", b.hip_width, 1.0, "m", "chosen: not in the paper");
  l.positive("body.foot_width", b.foot_width, 1.0, "m", "chosen: not in the paper");
  l.real("body.heel_length", b.heel_length, 0.0, 1.0, "m", "chosen: not in the paper");
  l.real("body.ankle_height", b.ankle_height, 0.0, 1.0, "m", "chosen: not in the paper");

  auto& g = p.ground;
  l.positive("ground.stiffness", g.stiffness, 1e8, "N/m", "Sec. IV");
  l.real("ground.damping", g.damping, 0.0, 1e6, "N s/m", "Sec. IV");
  l.real("ground.mu", g.mu, 0.0, 10.0, "", "chosen: not in the paper");
  l.positive("ground.slip_velocity", g.slip_velocity, 1.0, "m/s", "chosen: not in the paper");
  l.choice("ground.friction", g.friction, {"regularised", "spring"},
           "A12: regularised Coulomb or a tangential spring to the touchdown point");
  l.real("ground.tangential_stiffness", g.tangential_stiffness, 0.0, 1e8, "N/m",
         "A12: Sec. IV's spring, read as acting tangentially too");
  l.real("ground.tangential_damping", g.tangential_damping, 0.0, 1e6, "N s/m",
         "A12: Sec. IV's damper, read as acting tangentially too");

  auto& s = p.sim;
  l.positive("sim.ts", s.ts, 0.1, "s", "Sec. IV: sample time Ts");
  l.positive("sim.cpg_dt", s.cpg_dt, 0.1, "s", "chosen: CPG step inside a sample");
  l.choice("sim.integrator", s.integrator, {"symplectic-euler", "rk4", "rkmerson"},
           "chosen: how the robot is integrated between samples");
  l.integer("sim.substeps", s.substeps, 1, 1000, "chosen: fixed steps per sample");
  l.positive("sim.accuracy", s.accuracy, 0.1, "", "chosen: accuracy of rkmerson");
  l.positive("sim.duration", s.duration, 3600.0, "s", "chosen: default walk length");
  l.positive("sim.gravity", s.gravity, 100.0, "m/s^2", "chosen: standard gravity");
  l.real("sim.fall_height", s.fall_height, 0.0, 1.0, "",
         "chosen: fall when the trunk is below this fraction of its start height");
  l.real("sim.fall_tilt_deg", s.fall_tilt, 0.0, 180.0, "deg",
         "chosen: fall when |trunk pitch| or |trunk roll| exceeds it", true, kDeg);
  l.positive("sim.max_rate", s.max_rate, 1e6, "rad/s or m/s",
             "chosen: the integration diverged when a generalized speed exceeds it");

  auto& in = p.init;
  l.real("init.hip_pitch_deg", in.hip_pitch, -90.0, 90.0, "deg", "chosen: upright", false, kDeg);
  l.real("init.knee_deg", in.knee, -90.0, 90.0, "deg", "chosen: upright", false, kDeg);
  l.real("init.ankle_pitch_deg", in.ankle_pitch, -90.0, 90.0, "deg", "chosen: upright", false,
         kDeg);
  l.positive("analysis.contact_force", p.analysis.contact_force, 1e3, "N",
             "chosen: a foot is loaded above this normal force");
  l.positive("analysis.max_gap", p.analysis.max_gap, 10.0, "s",
             "issue 8: a longer airborne gap inside a stance is a hop");
  l.positive("analysis.min_swing", p.analysis.min_swing, 10.0, "s",
             "chosen: shorter lifts of a foot are bounces, not swings");
  l.positive("analysis.min_stance", p.analysis.min_stance, 10.0, "s",
             "chosen: shorter contacts are scuffs, not steps");
  l.positive("analysis.stride_tolerance", p.analysis.stride_tolerance, 1.0, "",
             "entrainment: stride periods within this fraction of the final one");
  return l.specs;
}

void Params::validate() const {
  Params copy = *this;
  for (const auto& s : describeParams(copy)) {
    if (s.kind == ParamSpec::Kind::kInteger && (*s.integer < s.lo || *s.integer > s.hi))
      throw ParamError(fmt::format("{} = {}: must be {}", s.key, *s.integer, rangeText(s)));
    if (s.kind != ParamSpec::Kind::kReal) continue;
    const double x = *s.real / s.scale;
    if (auto e = checkReal(s, x); !e.empty())
      throw ParamError(fmt::format("{} = {}: {}", s.key, formatReal(*s.real, s.scale), e));
  }
  if (body.foot_width > body.hip_width)
    throw ParamError(fmt::format(
        "body.foot_width = {}: must not exceed body.hip_width = {} m (the feet would overlap)",
        body.foot_width, body.hip_width));
  if (body.heel_length >= body.foot.length)
    throw ParamError(fmt::format("body.heel_length = {}: must be below body.foot_length = {} m",
                                 body.heel_length, body.foot.length));
  const double ratio = sim.ts / sim.cpg_dt;
  if (sim.cpg_dt > sim.ts || std::fabs(ratio - std::round(ratio)) > 1e-9)
    throw ParamError(
        fmt::format("sim.cpg_dt = {}: must divide sim.ts = {} s into a whole number of steps",
                    sim.cpg_dt, sim.ts));
}

Params loadParams(const std::string& path) {
  {
    std::ifstream probe(path);
    if (!probe) throw ParamError(fmt::format("{}: cannot open parameter file", path));
  }
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ParamError(fmt::format("{}:{}:{}: TOML syntax error: {}", path, e.source().begin.line,
                                 e.source().begin.column, std::string(e.description())));
  }
  Params p;
  auto specs = describeParams(p);
  for (auto&& [section, node] : doc) {
    const std::string sec(section.str());
    const auto* tbl = node.as_table();
    if (!tbl)
      throw ParamError(
          fmt::format("{}: '{}' must be a [section] (sections: {})", path, sec, sectionsOf(specs)));
    for (auto&& [name, value] : *tbl) {
      const std::string key = sec + "." + std::string(name.str());
      ParamSpec* s = findSpec(specs, key);
      if (!s) throw ParamError(fmt::format("{}: {}", path, unknownKeyMessage(specs, key)));
      if (auto e = setFromNode(*s, value); !e.empty())
        throw ParamError(fmt::format("{}: {}", path, e));
    }
  }
  try {
    p.validate();
  } catch (const ParamError& e) {
    throw ParamError(fmt::format("{}: {}", path, e.what()));
  }
  return p;
}

void applyOverrides(Params& p, const std::vector<std::string>& overrides) {
  auto specs = describeParams(p);
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos)
      throw ParamError(fmt::format("--set {}: expected section.key=value", o));
    const std::string key = o.substr(0, eq), text = o.substr(eq + 1);
    ParamSpec* s = findSpec(specs, key);
    if (!s) throw ParamError(fmt::format("--set {}: {}", o, unknownKeyMessage(specs, key)));
    if (auto e = setFromText(*s, text); !e.empty())
      throw ParamError(fmt::format("--set {}: {} = {}: {}", o, key, text, e));
  }
  try {
    p.validate();
  } catch (const ParamError& e) {
    throw ParamError(fmt::format("--set: {}", e.what()));
  }
}

std::string formatParams(const Params& p, const std::string& header) {
  Params copy = p;
  std::string out;
  std::istringstream hs(header);
  for (std::string line; std::getline(hs, line);) out += "# " + line + "\n";
  std::string last;
  for (const auto& s : describeParams(copy)) {
    const auto dot = s.key.find('.');
    const std::string sec = s.key.substr(0, dot);
    if (sec != last) {
      out += "\n[" + sec + "]\n";
      last = sec;
    }
    std::string comment = s.unit.empty() ? s.note : "[" + s.unit + "] " + s.note;
    out += fmt::format("{} = {}  # {}\n", s.key.substr(dot + 1), valueText(s), comment);
  }
  return out;
}

}  // namespace cpgwalk
