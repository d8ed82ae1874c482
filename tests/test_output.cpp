// Output files: a long table's text does not depend on how its formatting is split between
// threads, and preparing a large buffer's pages leaves its contents alone (files/output.hpp,
// io/memory.hpp).
#include <sys/mman.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cpgwalk/version.hpp"
#include "files/output.hpp"
#include "files/sidecar.hpp"
#include "io/memory.hpp"

using namespace cpgwalk;

TEST_CASE("a long table's text is its rows formatted one after the other, and reads back exactly") {
  // 93 columns like the walk log: two full pairs of blocks, then a last pair with one block
  // of 7 rows
  const size_t cols = 93, rows = 4 * CsvTable::getBlockRows(cols) + 7;
  std::vector<std::string> names;
  for (size_t c = 0; c < cols; ++c) names.push_back("c" + std::to_string(c));
  CsvTable table(names);
  table.reserveRows(rows);
  std::vector<double> row(cols), all;
  for (size_t r = 0; r < rows; ++r) {
    for (size_t c = 0; c < cols; ++c)
      row[c] = c % 7 == 0 ? double(r % 2) : std::sin(0.37 * r + c) * std::pow(10.0, int(c % 9) - 4);
    table.addRow(row);
    all.insert(all.end(), row.begin(), row.end());
  }
  std::string expected;
  for (size_t c = 0; c < cols; ++c) expected += (c ? "," : "") + names[c];
  expected += '\n';
  for (size_t k = 0; k < all.size(); ++k)
    expected += formatNumber(all[k]) + ((k + 1) % cols ? "," : "\n");
  const std::string text = table.str();
  REQUIRE(text == expected);
  // every number reads back as the double it came from (the shortest round-trip text)
  size_t k = 0, at = text.find('\n') + 1;
  while (at < text.size()) {
    const size_t end = text.find_first_of(",\n", at);
    double x = 0.0;
    std::from_chars(text.data() + at, text.data() + end, x);
    REQUIRE(x == all[k++]);
    at = end + 1;
  }
  CHECK(k == all.size());
}

TEST_CASE("the pages prepared for a buffer lie inside it") {
  const std::uintptr_t page = 4096;
  // a buffer from 100 bytes into one page to 3 pages and 5 bytes later: the two whole pages
  const AlignedRange r = calcAlignedRange(100, 3 * page + 5, page);
  CHECK(r.first == page);
  CHECK(r.last == 3 * page);
  // aligned ends stay where they are
  const AlignedRange e = calcAlignedRange(page, 3 * page, page);
  CHECK(e.first == page);
  CHECK(e.last == 3 * page);
  // a buffer inside one page holds no whole page
  const AlignedRange none = calcAlignedRange(page + 1, 2 * page - 1, page);
  CHECK(none.first == none.last);
  // 2 MB pages inside a 5 MB buffer that starts off their grid
  const std::uintptr_t huge = std::uintptr_t(2) << 20, at = huge + 12345;
  const AlignedRange h = calcAlignedRange(at, at + 5 * (1 << 20), huge);
  CHECK(h.first == 2 * huge);
  CHECK(h.last == 3 * huge);
  CHECK(h.first >= at);
  CHECK(h.last <= at + 5 * (1 << 20));
}

TEST_CASE("populating pages maps them now and keeps what a buffer holds") {
  const std::size_t page = std::size_t(::sysconf(_SC_PAGESIZE)), n = 64 * page;
  void* m = ::mmap(nullptr, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  REQUIRE(m != MAP_FAILED);
  const auto resident = [&] {  // pages 1..63 mapped in memory now
    std::vector<unsigned char> in(n / page);
    REQUIRE(::mincore(m, n, in.data()) == 0);
    int k = 0;
    for (std::size_t i = 1; i < in.size(); ++i) k += in[i] & 1;
    return k;
  };
#ifdef MADV_POPULATE_WRITE
  const bool kernel_populates = ::madvise(m, page, MADV_POPULATE_WRITE) == 0;
#else
  const bool kernel_populates = false;
#endif
  if (kernel_populates) {
    CHECK(resident() == 0);  // untouched anonymous pages are not there yet
    populatePages(static_cast<char*>(m) + page, n - page);
    CHECK(resident() == 63);
  }
  ::munmap(m, n);
  // 5 MB: whole huge pages inside, partial pages at both ends; the values stay
  std::vector<std::uint64_t> v(5 * (1 << 20) / 8 + 123);
  for (size_t i = 0; i < v.size(); ++i) v[i] = i * 0x9E3779B97F4A7C15ull;
  adviseHugePages(v);
  populateElements(v, 0, v.size());
  bool same = true;
  for (size_t i = 0; i < v.size(); ++i) same = same && v[i] == i * 0x9E3779B97F4A7C15ull;
  CHECK(same);
  if (!kernel_populates) WARN("this kernel has no MADV_POPULATE_WRITE: populatePages does nothing");
}

TEST_CASE("a table's column units go into its sidecar, which still loads as a parameter file") {
  const std::filesystem::path dir = std::filesystem::path(CPGWALK_TEST_TMP) / "output-units";
  std::filesystem::create_directories(dir);
  CsvTable t({"t", "trunk_x", "ratio"});
  t.setUnit("t", "s").setUnit("trunk_x", "m");
  // a fallback table fills only the columns without a unit
  t.setUnits([](const std::string& c) { return c == "t" ? "min" : "-"; });
  t.addRow({0.0, 0.1, 2.0});
  const auto file = dir / "units.csv";
  Provenance prov;
  prov.command = "test";
  writeTable(t, file, defaultParams(), prov);
  const std::string side = readTextFile(sidecarPath(file));
  CHECK(side.find("[units]\n\"t\" = \"s\"\n\"trunk_x\" = \"m\"\n\"ratio\" = \"-\"\n") !=
        std::string::npos);
  // the column names of the CSV are as they were
  CHECK(readTextFile(file).rfind("t,trunk_x,ratio\n", 0) == 0);
  // the sidecar is still a parameter file (the units table is not parameters)
  const Params p = loadParams(sidecarPath(file).string());
  CHECK(p.cpg.u0 == defaultParams().cpg.u0);
  // a text CSV's units from its header
  const ColumnUnits u = calcHeaderUnits("a_s,b\n1,2\n", [](const std::string& c) {
    return c == "a_s" ? std::string("s") : std::string();
  });
  REQUIRE(u.size() == 2);
  CHECK(u[0].unit == "s");
  CHECK(u[1].unit.empty());
  // the sidecar read back: its header's lines, its parameters' text, its units
  prov.rerun = {"cpgwalk", "cpg", "--duration", "1"};
  prov.rerun_command_words = 2;
  writeTable(t, file, defaultParams(), prov);
  const Sidecar sc = readSidecar(sidecarPath(file));
  CHECK(sc.version == kVersion);
  CHECK(sc.command == "test");
  CHECK(sc.output == "units.csv");
  CHECK(sc.rerun == "cpgwalk cpg --params " + sidecarPath(file).string() + " --duration 1");
  CHECK(sc.outcome.empty());
  CHECK(sc.parameters == formatParams(defaultParams(), ""));
  CHECK(sc.units ==
        std::map<std::string, std::string>{{"t", "s"}, {"trunk_x", "m"}, {"ratio", "-"}});
  CHECK_THROWS_WITH(parseSidecar("# written by cpgwalk x\n[cpg\n", "bad.toml"),
                    Catch::StartsWith("bad.toml:2: not a sidecar"));
}
