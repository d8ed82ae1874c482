#pragma once
// A map: a list of cells (each a set of parameter values or a disturbance), each computed by
// one function into one row of a CSV, run in parallel, in shards and merged.
//
// The rows come out in cell order whatever the number of jobs; a cell's row depends on its
// index only, so one run, a run on any number of jobs and the merge of the shards of any
// split give the same bytes. A shard i/n computes the cells with index % n == i and writes a
// partial CSV (the same header, its rows only); mergeMapParts joins partials, checking that
// every cell of the map is there exactly once.
//
// CSV: the header, then one row per cell; the first column is `cell` (the index), the others
// are the map's columns, as text (numbers by formatNumber, words without commas).

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "files/output.hpp"

namespace cpgwalk {

// one share of a map's cells: those with index % count == index
struct MapShard {
  int index = 0;
  int count = 1;
  bool holds(size_t cell) const { return int(cell % size_t(count)) == index; }
  bool whole() const { return count == 1; }
};

// "i/n" with 0 <= i < n; throws ParamError naming the value and what is allowed
MapShard parseMapShard(const std::string& text);

// the rows of a map (or of a shard of it), by cell index
struct MapTable {
  std::vector<std::string> columns;  // without the leading `cell`
  std::vector<size_t> cells;         // increasing
  std::vector<std::vector<std::string>> rows;

  std::string str() const;  // the CSV text
  // the value at a cell and column (throws std::out_of_range naming them)
  const std::string& get(size_t cell, const std::string& column) const;
  double getNumber(size_t cell, const std::string& column) const;
};

struct MapRunOptions {
  int jobs = 0;       // parallel cells; 0: every core
  MapShard shard;     // which cells
  std::string label;  // progress lines on stderr: "[label] 12/360 cells, ..."; "" for none
  double progress_every = 5.0;  // [s] between progress lines
};

// one cell's row: one text per column
using MapCellFunction = std::function<std::vector<std::string>(size_t cell)>;

// Runs the cells of the shard in parallel; rows in cell order. A progress line on stderr
// (cells done, rate, ETA) at most every progress_every seconds and at the end.
MapTable runMap(const std::vector<std::string>& columns, size_t n_cells,
                const MapCellFunction& cell, const MapRunOptions& o);

// reads a map CSV written by MapTable::str(); throws ParamError naming the file and line
MapTable parseMapTable(const std::string& text, const std::string& source);

// the labels a column X of a map may hold, by their code (its column X_code): {"falls",
// "completes", "walks"} for an outcome coded 0, 1, 2
using MapLabels = std::map<std::string, std::vector<std::string>>;

// checks a map's values: every value a decimal number as the maps write them (nan and inf
// included; no hexadecimal, no spaces), except the labels of a column X that has a column
// X_code: a lowercase word, one label for each code throughout the table, and for a column of
// `labels` its code's label there; throws ParamError naming the source, cell, column and value
void validateMapValues(const MapTable& t, const std::string& source, const MapLabels& labels = {});

// the options that may differ between a shard and the merge that joins it
const std::vector<std::string>& getShardOptions();

// reads the partial CSVs of a shard run for a merge: each one's sidecar must name this version,
// the run's resolved parameters and its options (getShardOptions() aside); throws ParamError
// naming the part and the first difference
std::vector<MapTable> readMapParts(const std::vector<std::string>& files, const Params& p,
                                   const Provenance& prov);

// joins partial tables of a map of n_cells: the same columns, every cell exactly once;
// throws ParamError naming the first missing or repeated cell
MapTable mergeMapParts(const std::vector<MapTable>& parts, size_t n_cells);

// the number of jobs for `jobs` (0: every core, at least 1)
int calcMapJobs(int jobs);

}  // namespace cpgwalk
