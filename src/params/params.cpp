#include "params/params.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

#include "cpgwalk/paper_toml.hpp"
#include "params/toml_text.hpp"
#include "params/units.hpp"
#include "util/input.hpp"

namespace cpgwalk {
namespace {

template <class T>
constexpr bool kIsReal = std::is_same_v<std::remove_const_t<T>, double>;
template <class T>
constexpr bool kIsInteger = std::is_same_v<std::remove_const_t<T>, int>;
template <class T>
constexpr bool kIsBoolean = std::is_same_v<std::remove_const_t<T>, bool>;

std::string formatReal(double v, double scale) {
  const double x = v / scale;
  // in file units (deg): the 15 digits a typed value reads back as, more where they would not
  // give the same field value (a sidecar loads back to the very walk)
  if (scale != 1.0)
    for (int digits = 15;; ++digits) {
      const std::string s = fmt::format("{:.{}g}", x, digits);
      if (digits == 17 || std::strtod(s.c_str(), nullptr) * scale == v) return s;
    }
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string choiceList(const Bounds& b) {
  std::string out = "one of";
  for (auto c : b.choices)
    if (!c.empty()) out += fmt::format(" \"{}\"", c);
  return out;
}

// what a key allows, for the error messages
template <class T>
std::string rangeText(const std::string& key, const Bounds& b) {
  if constexpr (kIsBoolean<T>) {
    return "true or false";
  } else if constexpr (std::is_enum_v<T>) {
    return choiceList(b);
  } else {
    const std::string& unit = getKeyDoc(key).unit;
    return fmt::format("{}a number in {}{}, {}]{}", kIsInteger<T> ? "an integer, " : "",
                       b.lo_open ? "(" : "[", formatReal(b.lo, 1.0), formatReal(b.hi, 1.0),
                       unit.empty() ? "" : " " + unit);
  }
}

// the value of a field in file units, as TOML text
template <class T>
std::string valueText(const Bounds& b, const T& v) {
  if constexpr (kIsReal<T>) {
    return formatReal(v, b.scale);
  } else if constexpr (kIsInteger<T>) {
    return std::to_string(v);
  } else if constexpr (kIsBoolean<T>) {
    return v ? "true" : "false";
  } else {
    return fmt::format("\"{}\"", b.choices.at(static_cast<size_t>(v)));
  }
}

// "" when x (in file units) is inside the bounds, else what is allowed
template <class T>
std::string checkNumber(const std::string& key, const Bounds& b, double x) {
  if (!std::isfinite(x)) return "must be a finite number, " + rangeText<T>(key, b);
  const bool below = b.lo_open ? !(x > b.lo) : x < b.lo;
  if (below || x > b.hi) return "must be " + rangeText<T>(key, b);
  return "";
}

// The one value parser: sets a field from a TOML node; returns "" or an error text
// "key = value: why" with the value as written.
template <class T>
std::string setFromNode(const std::string& key, const Bounds& b, T& field, const toml::node& node) {
  std::ostringstream os;
  node.visit([&os](auto&& n) { os << n; });
  const std::string head = fmt::format("{} = {}: ", key, os.str());
  if constexpr (kIsReal<T> || kIsInteger<T>) {
    double x;
    if (auto i = node.as_integer())
      x = static_cast<double>(i->get());
    else if (auto f = node.as_floating_point(); f && kIsReal<T>)
      x = f->get();
    else
      return head + "wrong type, must be " + rangeText<T>(key, b);
    if (auto e = checkNumber<T>(key, b, x); !e.empty()) return head + e;
    if constexpr (kIsReal<T>)
      field = x * b.scale;
    else
      field = static_cast<int>(x);
  } else if constexpr (kIsBoolean<T>) {
    auto v = node.as_boolean();
    if (!v) return head + "wrong type, must be true or false";
    field = v->get();
  } else {
    auto str = node.as_string();
    for (size_t i = 0; str && i < b.choices.size(); ++i)
      if (!b.choices[i].empty() && b.choices[i] == str->get()) {
        field = static_cast<T>(i);
        return "";
      }
    return head + "must be " + choiceList(b);
  }
  return "";
}

// the sections of the file, in order, and the keys of each
struct KeyIndex {
  std::vector<std::string> keys;
  explicit KeyIndex(const Params& p) {
    visitParams(p,
                [&](const std::string& key, const Bounds&, const auto&) { keys.push_back(key); });
  }
  std::string sections() const {
    std::string out, last;
    for (const auto& k : keys) {
      const std::string sec = k.substr(0, k.find('.'));
      if (sec == last) continue;
      out += (out.empty() ? "" : ", ") + sec;
      last = sec;
    }
    return out;
  }
  std::string keysOf(const std::string& section) const {
    std::string out;
    for (const auto& k : keys)
      if (k.compare(0, section.size() + 1, section + ".") == 0)
        out += (out.empty() ? "" : ", ") + k.substr(section.size() + 1);
    return out;
  }
  std::string unknownKeyMessage(const std::string& key) const {
    const auto dot = key.find('.');
    const std::string sec = key.substr(0, dot);
    const std::string known = keysOf(sec);
    if (dot == std::string::npos || known.empty())
      return fmt::format("unknown key '{}' (sections: {})", key, sections());
    return fmt::format("unknown key '{}' (keys of [{}]: {})", key, sec, known);
  }
};

// (any Params will do: only its keys are read)
const KeyIndex& keyIndex(const Params& p) {
  static const KeyIndex index(p);
  return index;
}

// sets `key` of p from a TOML node; returns false when p has no such key
bool setKey(Params& p, const std::string& key, const toml::node& node, std::string& error) {
  bool found = false;
  visitParams(p, [&](const std::string& k, const Bounds& b, auto& field) {
    if (found || k != key) return;
    found = true;
    error = setFromNode(k, b, field, node);
  });
  return found;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// one `key = value  # comment` line of a TOML file, split; false for other lines
struct KeyLine {
  std::string name, value, comment;
};
bool splitKeyLine(const std::string& line, KeyLine& out) {
  const std::string t = trim(line);
  if (t.empty() || t[0] == '#' || t[0] == '[') return false;
  const auto eq = t.find('=');
  if (eq == std::string::npos) return false;
  out.name = trim(t.substr(0, eq));
  bool quoted = false;
  size_t hash = std::string::npos;
  for (size_t i = eq + 1; i < t.size(); ++i) {
    if (t[i] == '"') quoted = !quoted;
    if (t[i] == '#' && !quoted) {
      hash = i;
      break;
    }
  }
  out.value = trim(t.substr(eq + 1, hash == std::string::npos ? std::string::npos : hash - eq - 1));
  out.comment = hash == std::string::npos ? "" : trim(t.substr(hash + 1));
  return true;
}

// "[unit] note" -> unit, note ("[-]" is no unit)
KeyDoc parseComment(const std::string& comment) {
  KeyDoc d;
  d.note = comment;
  if (!comment.empty() && comment[0] == '[') {
    const auto close = comment.find(']');
    if (close != std::string::npos) {
      d.unit = comment.substr(1, close - 1);
      if (d.unit == "-") d.unit.clear();
      d.note = trim(comment.substr(close + 1));
    }
  }
  return d;
}

// key -> unit and note, from the comments of the embedded paper.toml
const std::map<std::string, KeyDoc>& keyDocs() {
  static const std::map<std::string, KeyDoc> docs = [] {
    std::map<std::string, KeyDoc> m;
    std::istringstream in{std::string(getPaperToml())};
    std::string section;
    for (std::string line; std::getline(in, line);) {
      const std::string t = trim(line);
      if (!t.empty() && t[0] == '[') section = t.substr(1, t.find(']') - 1);
      KeyLine kl;
      if (splitKeyLine(line, kl)) m[section + "." + kl.name] = parseComment(kl.comment);
    }
    return m;
  }();
  return docs;
}

std::string atLeast(double x) {
  return fmt::format("{:.15g}", x);
}

// the relations between keys that the bounds of single keys cannot express
void validateRelations(const Params& p) {
  const auto& body = p.body;
  const std::pair<const char*, const LinkParams*> links[] = {
      {"trunk", &body.trunk}, {"thigh", &body.thigh}, {"shank", &body.shank}, {"foot", &body.foot}};
  static constexpr const char* kAxes[] = {"ixx", "iyy", "izz"};
  for (const auto& [name, link] : links)
    for (int i = 0; i < 3; ++i) {
      // principal moments of a rigid body: each at most the sum of the other two
      const double others = link->inertia[(i + 1) % 3] + link->inertia[(i + 2) % 3];
      if (link->inertia[i] > others * (1 + 1e-12))
        throw ParamError(fmt::format(
            "body.{}_{} = {}: must not exceed body.{}_{} + body.{}_{} = {} kg m^2 (no rigid "
            "body has such inertia)",
            name, kAxes[i], atLeast(link->inertia[i]), name, kAxes[(i + 1) % 3], name,
            kAxes[(i + 2) % 3], atLeast(others)));
    }
  if (body.foot_width > body.hip_width)
    throw ParamError(fmt::format(
        "body.foot_width = {}: must not exceed body.hip_width = {} m (the feet would overlap)",
        body.foot_width, body.hip_width));
  if (body.heel_length >= body.foot.length)
    throw ParamError(fmt::format("body.heel_length = {}: must be below body.foot_length = {} m",
                                 body.heel_length, body.foot.length));
  if (body.ankle_height >= body.shank.length)
    throw ParamError(fmt::format("body.ankle_height = {}: must be below body.shank_length = {} m",
                                 body.ankle_height, body.shank.length));
  const auto& s = p.sim;
  const auto multiple = [](double a, double b) {
    const double r = a / b;
    return a >= b * (1 - 1e-12) && std::fabs(r - std::round(r)) <= 1e-9 * std::max(1.0, r);
  };
  if (!multiple(s.ts, s.cpg_dt))
    throw ParamError(fmt::format(
        "sim.cpg_dt = {}: must divide sim.ts = {} s into a whole number of steps", s.cpg_dt, s.ts));
  if (s.duration < s.ts)
    throw ParamError(fmt::format("sim.duration = {}: must be at least one sample sim.ts = {} s",
                                 s.duration, s.ts));
  if (!multiple(s.log_every, s.ts))
    throw ParamError(fmt::format("sim.log_every = {}: must be a whole multiple of sim.ts = {} s",
                                 s.log_every, s.ts));
  constexpr double kDeg = kRadPerDeg;  // [rad/deg]
  if (std::fabs(p.init.hip_pitch) > p.limits.hip)
    throw ParamError(
        fmt::format("init.hip_pitch_deg = {:.15g}: must be within +-limits.hip_deg = "
                    "{:.15g} deg",
                    p.init.hip_pitch / kDeg, p.limits.hip / kDeg));
  if (std::fabs(p.init.knee) > p.limits.knee)
    throw ParamError(
        fmt::format("init.knee_deg = {:.15g}: must be within +-limits.knee_deg = {:.15g} deg",
                    p.init.knee / kDeg, p.limits.knee / kDeg));
}

}  // namespace

Params::Params() : ParamSections{} {}

std::string_view getPaperToml() {
  return kPaperTomlText;
}

const KeyDoc& getKeyDoc(const std::string& key) {
  static const KeyDoc kNone;
  const auto& docs = keyDocs();
  const auto it = docs.find(key);
  return it == docs.end() ? kNone : it->second;
}

void Params::validate() const {
  visitParams(*this, [](const std::string& key, const Bounds& b, const auto& field) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(field)>>;
    if constexpr (kIsReal<T> || kIsInteger<T>) {
      const double x = static_cast<double>(field) / b.scale;
      if (auto e = checkNumber<T>(key, b, x); !e.empty())
        throw ParamError(fmt::format("{} = {}: {}", key, valueText(b, field), e));
    }
  });
  validateRelations(*this);
}

Params parseParamText(const std::string& text, const std::string& source, const Params* base) {
  const toml::table doc = parseTomlText(text, source);
  Params p = base ? *base : Params();
  std::set<std::string> given;
  for (auto&& [section, node] : doc) {
    const std::string sec(section.str());
    const auto* tbl = node.as_table();
    if (sec == kUnitsSection && tbl) continue;  // a sidecar's column units
    if (!tbl)
      throw ParamError(fmt::format("{}: '{}' must be a [section] (sections: {})", source, sec,
                                   keyIndex(p).sections()));
    for (auto&& [name, value] : *tbl) {
      const std::string key = sec + "." + std::string(name.str());
      std::string error;
      if (!setKey(p, key, value, error))
        throw ParamError(fmt::format("{}: {}", source, keyIndex(p).unknownKeyMessage(key)));
      if (!error.empty()) throw ParamError(fmt::format("{}: {}", source, error));
      given.insert(key);
    }
  }
  if (!base)
    visitParams(p, [&](const std::string& key, const Bounds&, const auto&) {
      if (!given.count(key)) throw ParamError(fmt::format("{}: {}: missing", source, key));
    });
  try {
    p.validate();
  } catch (const ParamError& e) {
    throw ParamError(fmt::format("{}: {}", source, e.what()));
  }
  return p;
}

Params defaultParams() {
  static const Params defaults =
      parseParamText(std::string(getPaperToml()), "data/params/paper.toml (built in)", nullptr);
  return defaults;
}

Params loadParams(const std::string& path) {
  std::string text;
  try {
    text = readInputText(path, "parameter file", kMaxParamFileBytes);
  } catch (const InputError& e) {
    throw ParamError(e.what());
  }
  const Params base = defaultParams();
  return parseParamText(text, path, &base);
}

namespace {

// the text with every control character as \xNN (for a one-line message)
std::string escapeControl(const std::string& s) {
  std::string out;
  for (char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    else
      out += c;
  return out;
}

}  // namespace

void applyOverrides(Params& p, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    for (size_t i = 0; i < o.size(); ++i)
      if (static_cast<unsigned char>(o[i]) < 0x20 || o[i] == 0x7f)
        throw ParamError(fmt::format(
            "--set {}: control character 0x{:02x} after '{}'; one key=value per --set",
            escapeControl(o), static_cast<unsigned char>(o[i]), escapeControl(o.substr(0, i))));
    const auto eq = o.find('=');
    if (eq == std::string::npos)
      throw ParamError(fmt::format("--set {}: expected section.key=value", o));
    const std::string key = trim(o.substr(0, eq)), text = trim(o.substr(eq + 1));
    // the value as it would be written in the file
    // the value as it would be written in the file; text that is no TOML value is a string
    // (so that a choice can be given as a bare word: --set limits.mode=stop)
    toml::table doc;
    try {
      doc = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
      doc.insert_or_assign("v", text);
    }
    const toml::node* node = doc.get("v");
    std::string error;
    if (!setKey(p, key, *node, error))
      throw ParamError(fmt::format("--set {}: {}", o, keyIndex(p).unknownKeyMessage(key)));
    if (!error.empty()) throw ParamError(fmt::format("--set {}: {}", o, error));
  }
  try {
    p.validate();
  } catch (const ParamError& e) {
    throw ParamError(fmt::format("--set: {}", e.what()));
  }
}

std::string formatParams(const Params& p, const std::string& header) {
  std::string out;
  std::istringstream hs(header);
  for (std::string line; std::getline(hs, line);) out += "# " + line + "\n";
  std::string last;
  visitParams(p, [&](const std::string& key, const Bounds& b, const auto& field) {
    const auto dot = key.find('.');
    const std::string sec = key.substr(0, dot);
    if (sec != last) {
      out += "\n[" + sec + "]\n";
      last = sec;
    }
    const KeyDoc& d = getKeyDoc(key);
    const std::string comment = d.unit.empty() ? d.note : "[" + d.unit + "] " + d.note;
    out += fmt::format("{} = {}  # {}\n", key.substr(dot + 1), valueText(b, field), comment);
  });
  return out;
}

std::string getParamText(const Params& p, const std::string& key) {
  std::string text;
  bool found = false;
  visitParams(p, [&](const std::string& k, const Bounds& b, const auto& field) {
    if (k != key) return;
    text = valueText(b, field);
    // a real key reads as a real (a whole number of degrees prints as "30")
    if constexpr (kIsReal<std::decay_t<decltype(field)>>)
      if (text.find_first_of(".en") == std::string::npos) text += ".0";
    found = true;
  });
  if (!found) throw ParamError(fmt::format("{}: no such parameter key", key));
  return text;
}

std::vector<std::string> getParamKeys() {
  std::vector<std::string> keys;
  const Params p = defaultParams();
  visitParams(p, [&](const std::string& k, const Bounds&, const auto&) { keys.push_back(k); });
  return keys;
}

std::string updateParamText(const std::string& text, const std::vector<ParamUpdate>& updates) {
  std::set<std::string> done;
  std::string out, section;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::string t = trim(line);
    if (!t.empty() && t[0] == '[') section = t.substr(1, t.find(']') - 1);
    KeyLine kl;
    if (splitKeyLine(line, kl))
      for (const auto& u : updates)
        if (u.key == section + "." + kl.name) {
          const KeyDoc d = parseComment(kl.comment);
          const std::string unit = d.unit.empty() ? "-" : d.unit;
          line = fmt::format("{} = {}  # [{}] {}", kl.name, u.value, unit, u.note);
          done.insert(u.key);
        }
    out += line + "\n";
  }
  for (const auto& u : updates)
    if (!done.count(u.key))
      throw ParamError(fmt::format("{}: no such key in the parameter file", u.key));
  return out;
}

std::string replaceMarkedLine(const std::string& text, const std::string& marker,
                              const std::string& line) {
  std::istringstream in(text);
  std::string out;
  bool found = false;
  for (std::string l; std::getline(in, l);) {
    if (l.rfind(marker, 0) == 0) {
      l = line;
      found = true;
    }
    out += l + "\n";
  }
  if (!found) throw ParamError("the parameter file has no line starting with '" + marker + "'");
  return out;
}

}  // namespace cpgwalk
