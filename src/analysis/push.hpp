#pragma once
// The push-recovery map (analysis_maps --map push): a 50 ms horizontal force on the trunk's
// centre of mass, forward, backward or sideways to the left, at `phases` phases of the stride x
// `magnitudes` impulses, once the walk has converged (`converge` s). The phase is measured from
// a left touchdown in stride periods of the unpushed walk (calcPushReference).
//
// The outcome of a pushed walk (classifyPushedWalk):
//   recovers  never falls, and from some touchdown on, within kRecoverStrides strides of the
//             push, every stride period stays within kRecoverTolerance of the unpushed walk's
//   walks-on  never falls, not back within that window
//   falls     (and when, after the push)

#include <SimTKcommon.h>

#include <array>
#include <string>
#include <vector>

#include "analysis/map.hpp"
#include "gait/gait.hpp"
#include "io/csv_table.hpp"
#include "params/params.hpp"

namespace cpgwalk {

struct PushDirection {
  const char* name;
  SimTK::Vec3 unit;  // ground frame
};
// forward, backward, sideways (to the left); their index is the CSV's direction_code
const std::array<PushDirection, 3>& getPushDirections();

constexpr double kPushDuration = 0.05;      // [s] chosen for the push map
constexpr double kRecoverTolerance = 0.01;  // stride period within 1 % of the limit cycle's
constexpr int kRecoverStrides = 10;         // ... within 10 strides of the push
constexpr int kConfirmStrides = 5;          // strides walked after that window
// outcome codes of a pushed walk (outcome_code; the walk maps' kFalls is 0 too)
constexpr int kPushFalls = 0, kPushWalksOn = 1, kPushRecovers = 2;

struct PushMap {
  int phases = 12, magnitudes = 10;
  double max_impulse = 1.5;  // [N s]
  double converge = 10.0;    // [s] before the first push
  size_t cellCount() const { return 3 * size_t(phases * magnitudes); }
};

// the unpushed walk: its stride period and its first left touchdown after `converge`
struct PushReference {
  double stride_s = NAN;  // median stride period after converge [s]
  double t_left = NAN;    // the first left touchdown at or after converge [s]
  double spread = NAN;    // largest |stride / stride_s - 1| after converge
  std::string outcome;    // of the unpushed walk
};

PushReference calcPushReference(const Params& p, const PushMap& pm);

// what a pushed walk did
struct PushOutcome {
  int code = kPushFalls;           // kPushFalls, kPushWalksOn, kPushRecovers
  std::string word;                // "falls", "walks-on", "recovers"
  double fall_after_s = NAN;       // t_end - t_push of a fall [s]
  double recovered_after_s = NAN;  // from the push to the first touchdown of the recovered run
};

// The classifier: a walk pushed at t_push that completed (or fell at t_end), with its
// touchdowns, against the unpushed walk's stride period ref_stride_s.
PushOutcome classifyPushedWalk(const std::vector<Touchdown>& touchdowns, bool completed,
                               double t_end, double t_push, double ref_stride_s);

// the labels of the push map's coded columns: direction (getPushDirections' order) and outcome
// (kPushFalls, kPushWalksOn, kPushRecovers)
const MapLabels& getPushLabels();

// the CSV's columns after `cell`, and each one's unit (the sidecar's [units] table)
const std::vector<std::string>& getPushColumns();
const ColumnUnits& getPushColumnUnits();
// cell's row: direction, phase, impulse, the pushed walk of p and its outcome
std::vector<std::string> calcPushRow(const Params& p, const PushMap& pm, const PushReference& ref,
                                     size_t cell);

}  // namespace cpgwalk
