#pragma once
// The stride-to-stride return map of a walk (C13): whether its per-stride states settle onto a
// cycle of k strides (k = 1: every stride alike, k = 2: two alternating strides, ...) that
// attracts them.
//
// The states x_0 .. x_{N-1} are one per stride (e.g. at each left touchdown: the stride period,
// the right foot's touchdown lag, the hip and knee angles). Over the last `window` strides, each
// component in units of its rms there (at least min_scale[i], where given: an angle that is near
// 0 at the touchdown is measured against a swing's size, not against its own noise), the
// sequence has a cycle of period k when every state of
// the window's second half lies within `tolerance` (max norm) of the state of the same phase in
// the window's last k strides: the cycle closes and the walk has stayed on it for half the
// window, so a drift of more than tolerance / (window / 2) per stride is no cycle. The cycle
// attracts when the distance to it does not grow over the window (the first half's largest at
// least the second half's) and the stride-to-stride change x_{n+k} - x_n shrinks: its mean over
// the window's last third over that of its first third, per k strides, is the contraction
// (about |multiplier|^k of the map's slowest mode, below 1 for an attracting cycle; NaN when the
// change is 0 in the first third). A sequence on the cycle through the whole window attracts
// whatever its contraction (its change is then measurement noise). The smallest such
// k <= max_period is the period.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "gait/gait.hpp"
#include "robot/joints.hpp"

namespace cpgwalk {

struct ReturnMapOptions {
  int max_period = 4;       // [strides] the longest cycle looked for
  int window = 16;          // [strides] the last strides examined
  double tolerance = 0.01;  // [-] of each component's rms: on the cycle
};

struct ReturnMap {
  int strides = 0;           // states given
  int period = 0;            // [strides] of the attracting cycle; 0: none
  double residual = NAN;     // [-] the window's second half's largest distance to the cycle, at
                             // `period` (at the k with the smallest one when there is none)
  double contraction = NAN;  // [-] per k strides, at that k (NaN: not measured)
  bool settled = false;      // on the cycle through the whole window (its change is noise)
  std::string why;           // "" when there is a cycle; else what fails
};

ReturnMap calcReturnMap(const std::vector<std::vector<double>>& states,
                        const ReturnMapOptions& o = {}, const std::vector<double>& min_scale = {});

// C13's per-stride states (calcReturnMap's input): one at each left
// touchdown from the second on: the left stride period [s], the right foot's touchdowns within
// that stride (since the previous left one): the first one's lag after the previous left
// touchdown [s] (the stride period when there is none) and their number [-] (1 in a walk), then
// at(t) of the touchdown's time t when given (the main walk: its hip and knee angles)
std::vector<std::vector<double>> calcStrideStates(
    const std::vector<Touchdown>& touchdowns,
    const std::function<std::vector<double>(double)>& at = {});
// the period of the attracting cycle of a walk's strides from its touchdowns' timing alone (the
// walk maps' column limit_cycle_strides, read by C13) [strides]; 0: none
int calcLimitCycleStrides(const GaitSummary& g);

}  // namespace cpgwalk
