#pragma once
// The paper's claims, each with a check computed from the simulation data, a threshold stated
// before the run, the measured value and a verdict (issue 5, in the spirit of ReScience).
//
// Inputs are the data files `make figures` writes: the main walk's log, the table of walk
// variants (readings and ablations, experiments/variants.hpp) and the CPG time-constant summary.
// A check that cannot be computed (a missing column or variant, a non-finite value) throws
// ClaimError: a broken pipeline is never reported as a verdict.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "gait/gait.hpp"
#include "io/table.hpp"
#include "params/params.hpp"

namespace cpgwalk {

class ClaimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Verdict { kReproduced, kPartly, kNotReproduced, kReported };
const char* verdictName(Verdict v);

struct Claim {
  Claim(std::string id_, std::string section_, std::string paper_, std::string check_)
      : id(std::move(id_)),
        section(std::move(section_)),
        paper(std::move(paper_)),
        check(std::move(check_)) {}

  std::string id;        // "C1"
  std::string section;   // where the paper makes it
  std::string paper;     // the claim, paraphrased
  std::string check;     // what is measured and the threshold, stated in advance
  std::string measured;  // the numbers
  Verdict verdict = Verdict::kNotReproduced;
  std::string why;  // one or two sentences: why it did or did not reproduce
};

// one row of data/walk-variants.csv, by column name
using VariantRow = std::map<std::string, double>;

struct ClaimInputs {
  Params params = defaultParams();
  const DataTable* walk = nullptr;             // data/walk.csv
  bool walk_completed = false;                 // data/walk-summary.json: outcome completed
  std::map<std::string, VariantRow> variants;  // data/walk-variants.csv by variant name
  std::vector<VariantRow> cpg_readings;        // data/cpg-time-constants-summary.csv
};

// reads data/walk-variants.csv (rows in experiments/variants.hpp order) into named rows
std::map<std::string, VariantRow> readVariantRows(const std::string& path,
                                                  const std::vector<std::string>& names);
std::vector<VariantRow> readRows(const std::string& path);

std::vector<Claim> evaluateClaims(const ClaimInputs& in);

}  // namespace cpgwalk
