#pragma once
// The walk: the robot, the controllers and the CPG in the sample-update-apply loop of Sec. IV.
//
// Every Ts: (1) sample the joints, the trunk and the foot forces; (2) feed the CPG and update
// it (Controller::update); (3) hold the new torques while the robot is integrated to the next
// sample (RobotIntegrator). The loop and its run state are sim/walk_run.hpp's WalkRun; the
// Walker adds the log, the gait samples and the fall detector. Every sample's GaitSample is
// recorded; every log_every seconds a row goes into the log. A fall (trunk too low or tilted, a
// knee on the ground) or a divergence (a non-finite or runaway state) ends the walk as an
// outcome, not an error: the log is complete up to that time. The Walker does not judge the
// walk: its gait and verdict are the analysis layer's (judgeWalk, gait/walk_result.hpp).

#include <functional>
#include <memory>
#include <string>

#include "control/controllers.hpp"
#include "io/csv_table.hpp"
#include "robot/forces.hpp"
#include "robot/model.hpp"
#include "sim/gait_sample.hpp"
#include "sim/integrator.hpp"
#include "sim/walk_run.hpp"

namespace cpgwalk {

enum class Outcome { kCompleted, kFell, kDiverged };
const char* outcomeName(Outcome o);

// a force pulse on the trunk's centre of mass (the push-recovery map's), held over the
// samples from t_start on for duration, like the torques (both rounded to whole samples)
struct TrunkPush {
  double t_start = 0.0;    // [s]
  double duration = 0.0;   // [s]; 0: no push
  SimTK::Vec3 force{0.0};  // ground frame [N]
};

struct WalkOptions {
  // the walk of the parameters: sim.duration and sim.log_every
  explicit WalkOptions(const Params& p) : duration(p.sim.duration), log_every(p.sim.log_every) {}
  double duration;                         // [s]
  double log_every;                        // [s] between log rows (rounded to a multiple of Ts)
  ForceSwitches switches;                  // for ablations and tests
  bool feedback = true;                    // the stretch reflex of eqs. 4-5
  bool timing = false;                     // time the Simbody stages and the force (make bench)
  TrunkPush push;                          // none by default
  CpgStep cpg_step;                        // another CPG (controllers.hpp); empty: the network's
  std::function<void(double t)> progress;  // called about every simulated second
};

// what a walk did: its outcome, its log and its every-sample record (not judged)
struct WalkRecord {
  Outcome outcome = Outcome::kCompleted;
  double t_end = 0.0;  // [s]
  std::string reason;  // why the walk ended early
  CsvTable log{{}};
  std::vector<GaitSample> samples;      // every sample
  std::vector<double> no_up_crossings;  // [s] the left hip NO's upward zero crossings, every sample
  double wall_s = 0.0;                  // [s]
  StageSeconds wall_stages;             // with WalkOptions::timing: each Simbody stage [s]
  double wall_force_s = 0.0;            // with WalkOptions::timing: the robot's Force::Custom [s]
  long samples_run = 0;
};

class Walker {
 public:
  explicit Walker(const Params& p);
  ~Walker();

  const RobotModel& model() const { return *model_; }
  WalkRecord run(const WalkOptions& opts);

 private:
  Params p_;
  std::unique_ptr<RobotModel> model_;
};

// the log's column names (see README)
std::vector<std::string> walkLogColumns(const RobotModel& m);

}  // namespace cpgwalk
