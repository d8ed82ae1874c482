// The walk variants of data/params/variants.toml: the built-in list is the file, every
// variant's overrides apply to the parameter file and change it, the C9 pairs differ by the
// paper's limits alone, and a bad file is rejected with one line naming the key and value.
#include <catch2/catch.hpp>
#include <fstream>
#include <set>
#include <sstream>

#include "params/params.hpp"
#include "report/variants.hpp"

using namespace cpgwalk;

namespace {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the message of the ParamError thrown by parsing `text` as a variants file
std::string parseError(const std::string& text) {
  try {
    parseVariantText(text, "bad-variants.toml");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "(no error)";
}

// the resolved parameters of the parameter file plus `sets`
std::string resolved(const std::vector<std::string>& sets) {
  Params p = defaultParams();
  applyOverrides(p, sets);
  return formatParams(p, "");
}

const std::string kGood = "[[variant]]\nname = \"a\"\nlabel = \"A\"\nsets = []\nabout = \"C1\"\n";

}  // namespace

TEST_CASE("the built-in variants are data/params/variants.toml") {
  // the embedded copy is the file as built (a stale build would differ)
  CHECK(std::string(getVariantsToml()) ==
        readTextFile(CPGWALK_SOURCE_DIR "/data/params/variants.toml"));
  const auto& v = getVariants();
  // one variant per [[variant]] table of the file, counted in its text
  const std::string text(getVariantsToml());
  size_t tables = 0;
  for (size_t i = text.find("\n[[variant]]"); i != std::string::npos;
       i = text.find("\n[[variant]]", i + 1))
    ++tables;
  REQUIRE(tables >= 30);
  REQUIRE(v.size() == tables);
  CHECK(v.front().name == "paper-toml");  // the reference comes first
  CHECK(v.front().sets.empty());
  CHECK(getLimitPairs().size() == 4);
}

TEST_CASE("every variant's overrides apply cleanly to the parameter file and change it") {
  const std::string base = resolved({});
  std::set<std::string> seen = {base};
  for (const auto& v : getVariants()) {
    INFO(v.name);
    const std::string p = resolved(v.sets);  // (getVariants has applied them already)
    CHECK(!v.label.empty());
    CHECK(!v.about.empty());
    if (v.name == "paper-toml") continue;
    CHECK(p != base);              // an override that changes nothing would be a silent copy
    CHECK(seen.insert(p).second);  // and no two variants walk the same parameters
  }
}

TEST_CASE("each C9 pair differs by the paper's 30/50 deg limits alone") {
  for (const auto& pair : getLimitPairs()) {
    INFO(pair.with << " / " << pair.without);
    std::vector<std::string> sets = getVariant(pair.with).sets;
    sets.insert(sets.end(), {"limits.hip_deg=180", "limits.knee_deg=180"});
    CHECK(resolved(sets) == resolved(getVariant(pair.without).sets));
    CHECK(resolved(getVariant(pair.with).sets) != resolved(getVariant(pair.without).sets));
  }
}

TEST_CASE("a bad variants file is rejected with one line naming the key, value and allowed") {
  using Catch::Matchers::Contains;
  CHECK(parseVariantText(kGood, "good.toml").variants.size() == 1);
  CHECK_THAT(parseError(kGood + kGood),
             Contains("bad-variants.toml:6: variant[2]: name = 'a': must be unique"));
  CHECK_THAT(parseError("[[variant]]\nname = \"a b\"\nlabel = \"A\"\nsets = []\nabout = \"x\"\n"),
             Contains("variant[1]: name = 'a b'") && Contains("letters, digits"));
  CHECK_THAT(
      parseError(
          "[[variant]]\nname = \"a\"\nlabel = \"A\"\nsets = [\"cpg.tua=1\"]\nabout = \"\"\n"),
      Contains("sets = [ 'cpg.tua=1' ]") && Contains("unknown key 'cpg.tua'"));
  CHECK_THAT(
      parseError(
          "[[variant]]\nname = \"a\"\nlabel = \"A\"\nsets = [\"cpg.u0=-1\"]\nabout = \"\"\n"),
      Contains("--set cpg.u0=-1: cpg.u0 = -1: must be"));
  CHECK_THAT(parseError("[[variant]]\nname = \"a\"\nlabel = 3\nsets = []\nabout = \"\"\n"),
             Contains("label = 3: must be a string"));
  CHECK_THAT(parseError("[[variant]]\nname = \"a\"\nlabel = \"A\"\nsets = \"x=1\"\nabout = \"\"\n"),
             Contains("sets = 'x=1': must be an array of strings"));
  CHECK_THAT(parseError("[[variant]]\nname = \"a\"\nlabel = \"A\"\nsets = []\n"),
             Contains("about = (missing): must be given"));
  CHECK_THAT(parseError(kGood + "colour = \"red\"\n"),
             Contains("colour = 'red': unknown key (keys: name, label, sets, about)"));
  CHECK_THAT(parseError(kGood + "[[limit_pair]]\nwith = \"a\"\nwithout = \"b\"\n"),
             Contains("limit_pair[1]: without = 'b': must name a [[variant]]"));
  CHECK_THAT(parseError("[variant]\nname = \"a\"\n"), Contains("must be [[variant]] tables"));
  CHECK_THAT(parseError("[[variants]]\nname = \"a\"\n"),
             Contains("variants = ") && Contains("unknown key"));
  CHECK_THAT(parseError(""), Contains("at least one [[variant]]"));
  CHECK_THAT(parseError("[[variant]\n"), Contains("bad-variants.toml:1:") && Contains("syntax"));
  CHECK_THAT(
      parseError(kGood + "[[variant]]\nname = \"A\"\nlabel = \"A\"\nsets = []\nabout = \"x\"\n"),
      Contains("name = 'A': must be unique, also ignoring case"));
  const std::string pair = "[[limit_pair]]\nwith = \"a\"\nwithout = \"b\"\n";
  CHECK_THAT(parseError(kGood +
                        "[[variant]]\nname = \"b\"\nlabel = \"B\"\nsets = [\"cpg.u0=4\"]\n"
                        "about = \"x\"\n" +
                        pair + pair),
             Contains("limit_pair[2]: with = 'a': must not repeat an earlier pair"));
  CHECK_THAT(parseError(kGood + "[[limit_pair]]\nwith = \"a\"\nwithout = \"a\"\n"),
             Contains("limit_pair[1]: without = 'a': must name another variant than with"));
  // every message is one line that names the file
  for (const std::string& bad : {std::string("x"), kGood + kGood, std::string("[[variant]]\n")}) {
    const std::string e = parseError(bad);
    CHECK_THAT(e, Contains("bad-variants.toml") && !Contains("\n"));
  }
}

TEST_CASE("a variant that does not exist is an error naming the variants") {
  using Catch::Matchers::Contains;
  CHECK(getVariant("no-feedback").sets.size() == 2);
  CHECK_THROWS_WITH(getVariant("no-fedback"),
                    Contains("'no-fedback': no such variant") && Contains("no-feedback"));
}
