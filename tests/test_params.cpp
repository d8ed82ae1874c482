// The parameter file: it equals the built-in defaults, covers every key, and bad input is
// rejected with one line naming the file, key, value and what is allowed.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "files/output.hpp"
#include "params/params.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

namespace {

const std::string kPaperToml = std::string(CPGWALK_SOURCE_DIR) + "/data/params/paper.toml";

fs::path writeTemp(const std::string& name, const std::string& text) {
  fs::create_directories(CPGWALK_TEST_TMP);
  const fs::path p = fs::path(CPGWALK_TEST_TMP) / name;
  std::ofstream(p) << text;
  return p;
}

// the message of the ParamError thrown by loading `text` as a parameter file
std::string loadError(const std::string& text) {
  const fs::path p = writeTemp("bad.toml", text);
  try {
    loadParams(p.string());
  } catch (const ParamError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string overrideError(const std::string& o) {
  Params p = defaultParams();
  try {
    applyOverrides(p, {o});
  } catch (const ParamError& e) {
    return e.what();
  }
  return "(no error)";
}

// every key = value line of the resolved parameters, for comparing two Params
std::vector<std::string> valuesOf(const Params& p) {
  std::vector<std::string> out;
  std::istringstream in(formatParams(p, ""));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("the built-in defaults are paper.toml - every key has a value, a unit and a source") {
  // the embedded copy is the file as built (a stale build would differ)
  CHECK(std::string(getPaperToml()) == readTextFile(kPaperToml));
  CHECK(valuesOf(loadParams(kPaperToml)) == valuesOf(defaultParams()));
  // every key of the table is in the file with a note; the file has no key the table lacks
  const auto doc = toml::parse_file(kPaperToml);
  size_t keys = 0;
  const Params defaults = defaultParams();
  visitParams(defaults, [&](const std::string& key, const Bounds&, const auto&) {
    INFO("key " << key);
    CHECK(doc.at_path(key).node() != nullptr);
    CHECK_FALSE(getKeyDoc(key).note.empty());
    ++keys;
  });
  size_t in_file = 0;
  for (auto&& [section, node] : doc) in_file += node.as_table()->size();
  CHECK(in_file == keys);
  // units come from the file, "[-]" is none
  CHECK(getKeyDoc("cpg.tau").unit == "s");
  CHECK(getKeyDoc("cpg.u0").unit.empty());
  CHECK(getKeyDoc("limits.hip_deg").unit == "deg");
}

TEST_CASE("a file missing a key cannot be the defaults") {
  const std::string text = std::string(getPaperToml());
  const auto at = text.find("\nbeta = ");
  const std::string without = text.substr(0, at) + text.substr(text.find('\n', at + 1));
  CHECK_THROWS_WITH(parseParamText(without, "x.toml", nullptr),
                    Catch::Matchers::Contains("x.toml: cpg.beta: missing"));
}

TEST_CASE("the provenance notes of the file reach every sidecar") {
  const std::string text = formatParams(defaultParams(), "header");
  CHECK(text.find(fmt::format("k_h = {}  # [1/rad] chosen: search_walk (seed 1)",
                              defaultParams().feedback.k_h)) != std::string::npos);
  CHECK(text.find("kp_h = 300.0  # [N m/rad] eq. 6") != std::string::npos);
  CHECK(text.find("u0 = 5.0  # Table II: excitive tonic input") != std::string::npos);
}

TEST_CASE("a search writes its values into the parameter file with their provenance") {
  const std::string text = updateParamText(
      std::string(getPaperToml()),
      {{"feedback.k_h", "6.5", "chosen: search_walk (seed 7)"}, {"ankle.kd2", "0.25", "test"}});
  CHECK(text.find("k_h = 6.5  # [1/rad] chosen: search_walk (seed 7)\n") != std::string::npos);
  CHECK(text.find("kd2 = 0.25  # [N m s/rad] test\n") != std::string::npos);
  const Params p = parseParamText(text, "updated", nullptr);
  CHECK(p.feedback.k_h == 6.5);
  CHECK(p.ankle.kd2 == 0.25);
  CHECK(p.feedback.k_k == defaultParams().feedback.k_k);
  CHECK_THROWS_AS(updateParamText(text, {{"feedback.k_x", "1", "n"}}), ParamError);
}

TEST_CASE("the defaults carry the printed numbers of Tables I and II and Sec. III-IV") {
  const Params p = defaultParams();
  // (value, as printed, where)
  const std::tuple<double, double, const char*> printed[] = {
      {p.cpg.u0, 5.0, "Table II u0"},           {p.cpg.beta, 3.0, "Table II beta"},
      {p.cpg.w_ef, 2.0, "Table II w_ef"},       {p.cpg.w_lr, 2.0, "Table II w_lr"},
      {p.cpg.w_hk, 1.0, "Table II w_hk"},       {p.torque.kp_h, 300.0, "Sec. III-B kp_h"},
      {p.torque.kd_h, 10.0, "Sec. III-B kd_h"}, {p.torque.kp_k, 20.0, "Sec. III-B kp_k"},
      {p.torque.kd_k, 0.5, "Sec. III-B kd_k"},  {p.ground.stiffness, 40000.0, "Sec. IV k"},
      {p.ground.damping, 100.0, "Sec. IV c"},   {p.sim.ts, 0.0005, "Sec. IV Ts"}};
  for (const auto& [value, paper, where] : printed) {
    INFO(where);
    CHECK(value == paper);
  }
  CHECK(p.limits.hip == Approx(30.0 * M_PI / 180));
  CHECK(p.limits.knee == Approx(50.0 * M_PI / 180));
  const double total =
      p.body.trunk.mass + 2 * (p.body.thigh.mass + p.body.shank.mass + p.body.foot.mass);
  CHECK(total == Approx(2.8));  // Table I
}

TEST_CASE("resolved parameters read back as the same parameters") {
  Params p = defaultParams();
  applyOverrides(p, {"cpg.u0=4.25", "limits.mode=stop", "limits.hip_deg=25"});
  const fs::path f = writeTemp("roundtrip.toml", formatParams(p, "roundtrip"));
  CHECK(valuesOf(loadParams(f.string())) == valuesOf(p));
  CHECK(p.limits.hip == Approx(25.0 * M_PI / 180));
}

TEST_CASE("bad parameter files are rejected with file, key, value and allowed range") {
  using Catch::Matchers::Contains;
  const std::string file = (fs::path(CPGWALK_TEST_TMP) / "bad.toml").string();
  CHECK_THAT(loadError("[cpg]\ntua = 0.1\n"),
             Contains(file) && Contains("unknown key 'cpg.tua'") && Contains("tau_adapt"));
  CHECK_THAT(loadError("[cgp]\nu0 = 5\n"),
             Contains("unknown key 'cgp.u0'") && Contains("sections"));
  CHECK_THAT(loadError("[cpg]\nu0 = \"five\"\n"),
             Contains("cpg.u0") && Contains("wrong type") && Contains("five"));
  CHECK_THAT(loadError("[cpg]\nu0 = nan\n"), Contains("cpg.u0 = nan") && Contains("finite"));
  CHECK_THAT(loadError("[ground]\nstiffness = inf\n"),
             Contains("ground.stiffness = inf") && Contains("finite"));
  CHECK_THAT(loadError("[body]\nthigh_mass = -0.4\n"),
             Contains("body.thigh_mass = -0.4") && Contains("(0.0, 100.0] kg"));
  CHECK_THAT(loadError("[cpg]\ntau = -0.1\n"), Contains("cpg.tau = -0.1") && Contains("s"));
  CHECK_THAT(loadError("[limits]\nhip_deg = 200\n"),
             Contains("limits.hip_deg = 200") && Contains("180.0] deg"));
  CHECK_THAT(loadError("[limits]\nmode = \"soft\"\n"),
             Contains("limits.mode") && Contains("\"reference\""));
  CHECK_THAT(loadError("[body]\nfoot_width = 0.2\n"),
             Contains("body.foot_width = 0.2") && Contains("hip_width"));
  CHECK_THAT(loadError("[cpg\nu0 = 5\n"), Contains(file + ":1:") && Contains("syntax"));
  CHECK_THAT(loadError("u0 = 5\n"), Contains("'u0' must be a [section]"));
}

TEST_CASE("a missing parameter file is an error naming it") {
  try {
    loadParams("/nonexistent/params.toml");
    FAIL("no error");
  } catch (const ParamError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("/nonexistent/params.toml: cannot open"));
  }
}

TEST_CASE("bad overrides are rejected naming the override") {
  using Catch::Matchers::Contains;
  CHECK_THAT(overrideError("cpg.u0=abc"), Contains("--set cpg.u0=abc") && Contains("wrong type"));
  CHECK_THAT(overrideError("cpg.u0=nan"), Contains("finite"));
  CHECK_THAT(overrideError("cpg.u0"), Contains("expected section.key=value"));
  CHECK_THAT(overrideError("cpg.nope=1"), Contains("unknown key 'cpg.nope'"));
  CHECK_THAT(overrideError("sim.cpg_dt=0.0003"), Contains("whole number"));
  CHECK(overrideError("cpg.u0=4") == "(no error)");
}

TEST_CASE("a --set value is the TOML value it would be in the file") {
  using Catch::Matchers::Contains;
  CHECK(overrideError("cpg.u0=4.5e0") == "(no error)");
  CHECK(overrideError("limits.mode=\"stop\"") == "(no error)");
  CHECK(overrideError("limits.mode=stop") == "(no error)");  // a bare word is a string
  CHECK(overrideError("torque.knee_from_hip=true") == "(no error)");
  CHECK_THAT(overrideError("torque.knee_from_hip=1"), Contains("must be true or false"));
  CHECK_THAT(overrideError("sim.substeps=2.5"), Contains("sim.substeps = 2.5: wrong type"));
  CHECK_THAT(overrideError("cpg.u0=\"4\""), Contains("wrong type"));
  Params p = defaultParams();
  applyOverrides(p, {"sim.substeps=3", "limits.hip_deg=20"});
  CHECK(p.sim.substeps == 3);
  CHECK(p.limits.hip == Approx(20 * M_PI / 180));
}

TEST_CASE("relations between keys are validated with a one-line error") {
  using Catch::Matchers::Contains;
  // the triangle inequality of principal moments: Ixx + Izz >= Iyy for the foot
  CHECK_THAT(overrideError("body.foot_iyy=0.01"),
             Contains("body.foot_iyy = 0.01") && Contains("body.foot_izz + body.foot_ixx"));
  CHECK_THAT(overrideError("body.trunk_ixx=0.6"), Contains("body.trunk_ixx = 0.6"));
  CHECK(overrideError("body.trunk_ixx=0.55") == "(no error)");  // = Iyy + Izz: a flat plate
  CHECK_THAT(overrideError("body.heel_length=0.08"), Contains("body.foot_length"));
  CHECK_THAT(overrideError("body.ankle_height=0.09"), Contains("body.shank_length"));
  CHECK_THAT(overrideError("sim.log_every=0.0012"),
             Contains("sim.log_every = 0.0012") && Contains("multiple of sim.ts"));
  CHECK_THAT(overrideError("sim.cpg_dt=0.001"), Contains("whole number"));
  CHECK_THAT(overrideError("init.hip_pitch_deg=40"), Contains("limits.hip_deg"));
  for (const auto& e : {overrideError("body.foot_iyy=0.01"), overrideError("sim.log_every=1e-3x")})
    CHECK(e.find('\n') == std::string::npos);
}

TEST_CASE("an unwritable output folder is reported before any work") {
  const fs::path file = writeTemp("plain-file", "x");
  CHECK_THROWS_AS(ensureWritableDir(file), OutputError);          // a file, not a folder
  CHECK_THROWS_AS(ensureWritableDir(file / "sub"), OutputError);  // cannot be created
  CHECK_THROWS_AS(ensureWritableDir("/proc/cpgwalk-out"), OutputError);
  CHECK_NOTHROW(ensureWritableDir(fs::path(CPGWALK_TEST_TMP) / "new" / "folder"));
}

TEST_CASE("an output that is not committed leaves no file behind") {
  const fs::path target = fs::path(CPGWALK_TEST_TMP) / "never.csv";
  fs::remove(target);
  {
    AtomicFile f(target);
    f.stream() << "half";
  }
  CHECK_FALSE(fs::exists(target));
  for (const auto& entry : fs::directory_iterator(CPGWALK_TEST_TMP))
    CHECK(entry.path().filename().string().find("never.csv.tmp") == std::string::npos);
}

TEST_CASE("a value in degrees written to a file reads back as the same field value") {
  Params p = defaultParams();
  applyOverrides(p,
                 {"init.hip_pitch_deg=11.742033333333334", "ground.slope_deg=0.30000000000000004"});
  const Params q = parseParamText(formatParams(p, "test"), "formatted", nullptr);
  CHECK(q.init.hip_pitch == p.init.hip_pitch);  // bit for bit: a sidecar reruns its walk
  CHECK(q.ground.slope == p.ground.slope);
  // a typed value keeps its short text
  CHECK(formatParams(defaultParams(), "").find("hip_pitch_deg = 11.4087  #") != std::string::npos);
}
