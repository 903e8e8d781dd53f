// sim/: the one control loop of amos, over any robot (RobotIO), and what is built on it.
//
//   Loop.h            this file: the loop, its controller, observers and judge (no Simbody)
//   TrialJudge.h      the judge of a trial (success / reflex / timeout / left-lane / fell /
//                     diverged, NaN sensors included) over RobotIO and plain numbers
//   Limits.h          judges of a number of periods and of a simulated time
//   Trial.h           a trial: the loop on the simulated robot with the trial judge,
//                     TimeSeries.h (timeseries.csv) and the caller's observers
//   Learning.h        a convergence trial: the loop with ICO learning and episode resets
//   EnergyObserver.h  the servo bus and energy of a simulated trial
//   PhaseObserver.h   the phases of its climb, and its energy split by them
//   TrialProgress.h, Heartbeat.h  progress lines on stderr
//   NeuralController.h, OpenLoopGait.h  what drives the robot in trials
//   Bench.h           the timed trials of `amos bench`
// amos trial, learn, bench, robot, log and validate are configurations of runLoop; amos
// emulate is not (its model answers a host: app/EmulateCommand.cpp says why).
//
// May include: robot/, control/, energetics/, model/ (only where the Simbody robot is
// needed: the trial's geometry and body poses, episode resets, the physics-step energy),
// world/ (the climb's phases and the obstacle's profile, PhaseObserver), common/ and
// records/ (AtomicFile.h: the .part files). Never experiments/ or app/.
// Loop, TrialJudge and Limits include robot/ and model/Diverged.h only (library
// amos_sim_loop), so the loop runs against a fake robot (tests/sim) without Simbody.
//
// One period, as every copy of the loop did it before (#15), in this order:
//   stop requested?  -> end with outcome "stopped" (looked at before every period)
//   judge.before()   -> may end it     (e.g. a number of periods, a time limit)
//   s = robot.sense()                  (unless LoopOptions::sense is false)
//   judge.sensed(s)  -> may end it     (e.g. a NaN sensor: diverged)
//   m = controller.step(s); robot.command(m)   (unless there is no controller)
//   robot.advance()
//   observer.afterPeriod(robot, s, m)  for each observer, in the order given
//   judge.judge(robot, s, m) -> may end it
// An exception from a period goes to judge.failed(), which turns it into an end or
// rethrows it (the default). observer.finish() runs when the loop ended by a verdict.
#pragma once

#include <atomic>
#include <exception>
#include <string>
#include <vector>

#include "robot/RobotIO.h"

namespace amos::sim {

// What drives the robot: one step per period from the sensors read at its start.
class TrialController {
 public:
  virtual ~TrialController() = default;
  virtual MotorFrame step(const SensorFrame& s) = 0;
  virtual bool reflex() const { return false; }  // the robot ran into an obstacle
  // Extra values for the time series, named once in logNames().
  virtual std::vector<std::string> logNames() const { return {}; }
  virtual std::vector<double> logValues() const { return {}; }
};

// Why the loop ended: outcome (a word the judge chooses) and a human reason. Empty: go on.
struct Verdict {
  std::string outcome, reason;
  explicit operator bool() const { return !outcome.empty(); }
};

struct LoopEnd {
  Verdict verdict;
  long periods = 0;  // completed: advance() returned and the observers ran
};

// Watches the loop period by period (energy, time series, progress, counters).
class TrialObserver {
 public:
  virtual ~TrialObserver() = default;
  virtual void start(const RobotIO&) {}
  virtual void afterPeriod(const RobotIO&, const SensorFrame&, const MotorFrame&) {}
  virtual void finish(const LoopEnd&) {}
  // Extra values for the time series (sim/TimeSeries.h), after the controller's.
  virtual std::vector<std::string> logNames() const { return {}; }
  virtual std::vector<double> logValues() const { return {}; }
};

// Decides when the loop ends and why.
class Judge {
 public:
  virtual ~Judge() = default;
  virtual void start(const RobotIO&) {}
  // Before every period, the first one too (nothing sensed yet).
  virtual Verdict before(const RobotIO&) { return {}; }
  // After sense(), before the controller sees the frame.
  virtual Verdict sensed(const RobotIO&, const SensorFrame&) { return {}; }
  // After the observers of a completed period.
  virtual Verdict judge(const RobotIO& robot, const SensorFrame& s, const MotorFrame& m) = 0;
  // An exception thrown by a period (the robot, the controller, an observer): the end it
  // means, or rethrow it (`throw;`, the default).
  virtual Verdict failed(const RobotIO&, const std::exception&) { throw; }
};

struct LoopOptions {
  const std::atomic<bool>* stop = nullptr;  // set (SIGINT/SIGTERM/SIGHUP): ends before the next period
  bool sense = true;  // false: no sense() (the controller replays commands; amos log)
};

// The verdict of a stop request.
inline constexpr const char* kStoppedOutcome = "stopped";

// Runs periods until the judge (or a stop request) ends them. controller may be null:
// then nothing is commanded (the robot holds its last command).
LoopEnd runLoop(RobotIO& robot, TrialController* controller, const std::vector<TrialObserver*>& observers,
                Judge& judge, const LoopOptions& options = {});

// The first sensor of s that is NaN or infinite, as "us_right", "fc_R0", "joint_TR0",
// "roll", ...; empty if all are finite. current_a is not looked at (NaN: no sensor).
std::string firstNonFiniteSensor(const SensorFrame& s);

}  // namespace amos::sim
