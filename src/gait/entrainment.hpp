#pragma once
// Entrainment of the CPG by the body (claim C2: "after three steps the CPG is fully entrained"),
// measured on every 0.5 ms sample of a walk, by two measures of the CPG itself and one of the
// body:
//
//   NO period      cycle i of the left hip NO runs from its upward zero crossing c_i (theta_hat =
//                  y_e - y_f, linearly interpolated between samples) to c_{i+1}; its period
//                  P_i = c_{i+1} - c_i. Final period P = median of the cycles starting in the
//                  walk's second half. Settled from the first cycle i0 such that every later
//                  cycle has |P_i / P - 1| <= period_tolerance; it settles by step
//                  1 + (touchdowns before c_i0).
//   touchdown      each touchdown (a loaded-contact stance's start, scuffs excluded:
//   phase          gait/footfall.hpp) at t in cycle i has phase (t - c_i) / P_i in [0, 1). Final
//                  phase of each foot = its circular median over its touchdowns in the second
//                  half. Settled from the first touchdown k0 such that every later touchdown's
//                  phase is within phase_tolerance (cycles, modulo 1) of its foot's final
//                  phase (touchdowns after the last complete cycle have no phase and are
//                  left out; those before the first have none and are not settled); it
//                  settles by step k0 + 1.
//   stride period  GaitSummary::entrainment_step (gait/gait.hpp): every later stride within
//                  analysis.stride_tolerance of the final stride period.
//
// Locking: the final NO period equals the final stride period within period_tolerance (the CPG
// runs at the body's rhythm, not its own: the free CPG's period is reported beside it).
// Steady scatter: the largest deviation over the second half of each measure, reported so that
// a tolerance can be seen to lie above it.
//
// Inputs: the NO's upward crossings and the touchdowns (both from every sample), the walk's
// end. Limits: a walk shorter than three NO cycles or without touchdowns in both halves has no
// entrainment (the fields stay NaN / -1).

#include <array>
#include <cmath>
#include <vector>

#include "gait/gait.hpp"
#include "util/crossing.hpp"

namespace cpgwalk {

struct EntrainmentOptions {
  double period_tolerance = 0.0;  // [-] NO cycles within this fraction of the final period
  double phase_tolerance = 0.0;   // [cycle] touchdown phases within this of the final phase
};
// the options of a walk with parameters p (analysis.entrain_*): the one way to make them
EntrainmentOptions calcEntrainmentOptions(const Params& p);

struct Entrainment {
  std::vector<double> no_starts;          // [s] the NO's upward zero crossings c_i
  std::vector<double> no_periods;         // [s] P_i = c_{i+1} - c_i
  double no_period = NAN;                 // [s] final NO period (median of the second half)
  int no_cycle = -1;                      // first settled cycle i0 (-1: never)
  int no_step = -1;                       // the step it settles by (-1: never)
  double no_scatter = NAN;                // [-] max |P_i / P - 1| over the second half
  std::vector<double> phases;             // [cycle] each touchdown's phase (NaN outside a cycle)
  std::array<double, 2> phase{NAN, NAN};  // [cycle] each foot's final phase
  int phase_step = -1;                    // the step the phases settle by (-1: never)
  double phase_scatter = NAN;             // [cycle] max phase deviation over the second half
  double stride_period = NAN;             // [s] final stride period (GaitSummary)
  int stride_step = -1;                   // GaitSummary::entrainment_step
  bool locked = false;                    // |no_period / stride_period - 1| <= period_tolerance
};

// `no_up`: the NO's upward zero crossings in time order [s]; `g`: the walk's gait summary (its
// touchdowns, stride period and entrainment step); `t_end`: the walk's end [s]
Entrainment calcEntrainment(const std::vector<double>& no_up, const GaitSummary& g, double t_end,
                            const EntrainmentOptions& o);

// C2's reading of the paper's "after three steps": entrained by this touchdown
inline constexpr int kEntrainedByStep = 4;
// whether it is entrained (locked, NO period and touchdown phase settled) by that step
bool isEntrainedAsPaper(const Entrainment& e);

}  // namespace cpgwalk
