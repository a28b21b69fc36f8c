// One servo run: a ServoSession (loop/servo_session.h) stepped with the law's own twist until a stop
// rule or servo.max_iterations ends it, with a progress line.
#include "loop/servo_run.h"

#include "loop/progress.h"
#include "loop/servo_session.h"

namespace pmvs {

RunResult RunServo(const Scenario& sc, const RunOptions& opt) {
  ServoSession session(sc, opt);
  Progress progress(opt.progress, sc.servo.max_iterations);
  while (!session.done()) {
    const int it = session.iteration();
    const double error = session.command().error_norm;
    session.Step(session.command().v);
    progress.Update(it, error);
  }
  progress.Finish();
  return session.Finish();
}

}  // namespace pmvs
