// Observers: how measurements and writers watch a run without editing the loop.
//
// The engine calls an observer at the save times and at the check interval (Options::
// check_interval), never every step, so watching costs nothing in the step loop. An observer
// reads the system through its const accessors (System::state(), per-body accessors); it cannot
// change the state. Measurements that only need saved states are pure functions of the Trajectory
// instead (see trajectory.hpp).
#pragma once

namespace demcal::refsolver {

class System;
struct Summary;

class Observer {
 public:
  virtual ~Observer() = default;
  /// Once, before the first step, after the initial state is sampled by nothing yet.
  virtual void on_start(const System& /*system*/) {}
  /// At every save time t (s), including t = 0 and the final state, with the system at t.
  virtual void on_sample(double /*t*/, const System& /*system*/) {}
  /// Every Options::check_interval of simulated time. Return true to stop the run; the Summary
  /// then says termination == stop_condition, with `reason` as its message.
  virtual bool on_check(double /*t*/, const System& /*system*/, const char** /*reason*/) {
    return false;
  }
  /// Once, after the last step (also after an instability when run() does not throw).
  virtual void on_finish(const System& /*system*/, const Summary& /*summary*/) {}
};

}  // namespace demcal::refsolver
