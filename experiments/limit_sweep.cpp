// C9 as a sweep: walks with and without the paper's 30/50 deg joint limits (Sec. III-E) over a
// grid of CPG demand, where the CPG asks for more than the limits allow.
//
//   limit_sweep [--duration S] [--threads N] [common flags]
//
// The cells: torque.output_scale in {the parameter file's, 0.25, 0.5, 1 (eqs. 8-9 as printed)}
// x cpg.u0 in {the file's, 8, 12, 16}; then the file's walk pushed at t = 6 s for 50 ms (as the
// push map does, data/analysis/push.csv) forward and backward with 0.9, 1.2, 1.5 N s and
// sideways with 0.45, 0.6, 0.75 N s (the edge of what it recovers from). Each cell walks
// `--duration` s from standing twice, with
// the file's limits and without the paper's 30/50 deg (limits.hip_deg = limits.knee_deg = 180,
// cpgwalk's knee hyperextension stop kept in both, as the C9 variants do). The limits engage in a
// cell when its walk with them spends at least kEngaged of its time at one of them (their use
// measured as the walk variants measure it: report/variant_runs.hpp). Claim C9 counts, over the
// engaged cells, the walks that complete with and without the limits.
//
// data/limit-sweep.csv   cell, output_scale, u0, push (-1 none, 0 forward, 1 backward,
//                        2 sideways), impulse_Ns, with_t_end_s, with_completed, at_limits
//                        (fraction of the walk with them at a paper limit), engaged,
//                        without_t_end_s, without_completed

#include <fmt/format.h>

#include "gait/measures.hpp"
#include "harness.hpp"
#include "report/variant_runs.hpp"

using namespace cpgwalk;

namespace {
constexpr double kEngaged = 0.01;           // [-] at a paper limit for 1 % of the walk or more
constexpr double kLogEvery = 0.01;          // [s] the walks' log rows (the limit use reads them)
const double kScales[] = {0.25, 0.5, 1.0};  // [rad] besides the file's torque.output_scale
const double kU0[] = {8.0, 12.0, 16.0};     // [-] besides the file's cpg.u0
constexpr double kPushAt = 6.0, kPushFor = 0.05;  // [s]
struct Push {
  SimTK::Vec3 unit;
  double impulses[3];  // [N s]
};
const Push kPushes[] = {
    {{1, 0, 0}, {0.9, 1.2, 1.5}}, {{-1, 0, 0}, {0.9, 1.2, 1.5}}, {{0, 1, 0}, {0.45, 0.6, 0.75}}};
}  // namespace

int main(int argc, char** argv) {
  double duration = 20.0;
  int threads = 2;
  return runExperiment(
      argc, argv, "limit_sweep", "walks with and without the paper's joint limits (C9)",
      [&](CLI::App& app) {
        addRangeOption(app, "--duration", duration, "each walk [s]", 0.5, 600.0);
        addRangeOption(app, "--threads", threads, "parallel walks", 1, 64);
      },
      [&](Experiment& e) {
        std::vector<double> scales = {e.params.torque.output_scale}, u0s = {e.params.cpg.u0};
        scales.insert(scales.end(), std::begin(kScales), std::end(kScales));
        u0s.insert(u0s.end(), std::begin(kU0), std::end(kU0));
        if (e.quick) {
          duration = 1.0;
          scales.resize(2);
          u0s.resize(1);
        }
        std::vector<Variant> variants;  // with, without, cell by cell
        std::vector<TrunkPush> pushes;
        std::vector<std::pair<double, double>> push_cells;  // direction code, impulse [N s]
        const auto add = [&](const std::vector<std::string>& sets, const TrunkPush& push,
                             double code, double impulse) {
          variants.push_back({fmt::format("with-{}", variants.size() / 2), "", sets, "C9"});
          std::vector<std::string> off = sets;
          off.insert(off.end(), {"limits.hip_deg=180", "limits.knee_deg=180"});
          variants.push_back({fmt::format("without-{}", variants.size() / 2), "", off, "C9"});
          pushes.insert(pushes.end(), {push, push});
          push_cells.push_back({code, impulse});
        };
        for (double s : scales)
          for (double u : u0s)
            add({fmt::format("torque.output_scale={}", s), fmt::format("cpg.u0={}", u)}, {}, -1, 0);
        if (!e.quick)
          for (int d = 0; d < 3; ++d)
            for (double j : kPushes[d].impulses)
              add({}, {kPushAt, kPushFor, (j / kPushFor) * kPushes[d].unit}, d, j);
        e.say(fmt::format("{} cells, {} walks of {} s", variants.size() / 2, variants.size(),
                          duration));
        const std::vector<Params> vp = calcVariantParams(e.params, variants);
        const std::vector<WalkResult> runs =
            runVariantWalks(vp, duration, kLogEvery, threads, pushes);
        CsvTable t({"cell", "output_scale", "u0", "push", "impulse_Ns", "with_t_end_s",
                    "with_completed", "at_limits", "engaged", "without_t_end_s",
                    "without_completed"});
        int engaged = 0, with = 0, without = 0;
        for (size_t k = 0; k + 1 < variants.size(); k += 2) {
          const WalkOutcome a = calcVariantOutcome(variants[k], e.params, vp[k], runs[k]);
          const WalkOutcome b =
              calcVariantOutcome(variants[k + 1], e.params, vp[k + 1], runs[k + 1]);
          const double at = a.t_end > 0 ? a.getMeasure("t_at_paper_limits_s") / a.t_end : 0.0;
          const bool eng = at >= kEngaged;
          engaged += eng;
          with += eng && a.completed();
          without += eng && b.completed();
          t.addRow({double(k / 2), vp[k].torque.output_scale, vp[k].cpg.u0, push_cells[k / 2].first,
                    push_cells[k / 2].second, a.t_end, double(a.completed()), at, double(eng),
                    b.t_end, double(b.completed())});
        }
        e.writeTable("limit-sweep.csv",
                     t.setUnit("output_scale", getKeyDoc("torque.output_scale").unit)
                         .setUnits(findColumnUnitOrDimensionless));
        e.say(
            fmt::format("the limits engage in {} of {} cells; of those {} complete with them, {} "
                        "without",
                        engaged, variants.size() / 2, with, without));
      });
}
