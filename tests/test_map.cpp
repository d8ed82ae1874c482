// The map runner: cell order whatever the jobs, shards that merge into the same bytes.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <thread>

#include "analysis/map.hpp"
#include "files/output.hpp"
#include "params/params.hpp"

using namespace cpgwalk;

namespace {

const std::vector<std::string> kColumns = {"x", "y", "word"};
constexpr size_t kCells = 23;

// a cell whose row depends on its index only; later cells finish first
std::vector<std::string> fakeCell(size_t i) {
  std::this_thread::sleep_for(std::chrono::microseconds(200 * (kCells - i)));
  const double x = 0.1 * double(i);
  return {formatNumber(x), formatNumber(std::sin(x)), i % 3 ? "walks" : "falls"};
}

std::string runFake(int jobs, MapShard shard = {}) {
  MapRunOptions o;
  o.jobs = jobs;
  o.shard = shard;
  return runMap(kColumns, kCells, fakeCell, o).str();
}

}  // namespace

TEST_CASE("a map gives the same bytes on 1 and 2 jobs, rows in cell order") {
  const std::string one = runFake(1), two = runFake(2);
  CHECK(one == two);
  const MapTable t = parseMapTable(two, "two jobs");
  REQUIRE(t.cells.size() == kCells);
  for (size_t i = 0; i < kCells; ++i) CHECK(t.cells[i] == i);
  CHECK(t.getNumber(7, "y") == std::sin(0.1 * 7.0));  // read back exactly
  CHECK(t.get(9, "word") == "falls");
}

TEST_CASE("three shards merged give the bytes of the single run") {
  std::vector<MapTable> parts;
  size_t rows = 0;
  for (int i = 0; i < 3; ++i) {
    const std::string text = runFake(2, parseMapShard(std::to_string(i) + "/3"));
    parts.push_back(parseMapTable(text, "shard " + std::to_string(i)));
    rows += parts.back().rows.size();
  }
  CHECK(rows == kCells);
  CHECK(parts[1].cells.front() == 1);
  CHECK(mergeMapParts(parts, kCells).str() == runFake(1));
  // in any order of the parts
  std::swap(parts[0], parts[2]);
  CHECK(mergeMapParts(parts, kCells).str() == runFake(1));
}

TEST_CASE("a merge with a missing or repeated cell, or a bad shard, is refused") {
  std::vector<MapTable> parts = {parseMapTable(runFake(1, {0, 2}), "a")};
  CHECK_THROWS_WITH(mergeMapParts(parts, kCells), Catch::Contains("cell 1 of the 23 cells"));
  parts.push_back(parseMapTable(runFake(1, {0, 2}), "b"));
  CHECK_THROWS_WITH(mergeMapParts(parts, kCells), Catch::Contains("more than one part"));
  CHECK_THROWS_AS(parseMapShard("3/3"), ParamError);
  CHECK_THROWS_AS(parseMapShard("1/0"), ParamError);
  CHECK_THROWS_AS(parseMapShard("1/2x"), ParamError);
  CHECK(parseMapShard("2/5").holds(7));
  CHECK_THROWS_AS(parseMapTable("t,x\n1,2\n", "no-cell.csv"), ParamError);
}
