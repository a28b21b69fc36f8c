// SIGINT and SIGTERM, for a servo run and for a campaign: the one handler only sets a flag.
// A run sees it at the next frame, flushes its logs and writes summary.json with status
// "interrupted"; a campaign stops launching workers and tells the running ones to stop. The
// handler is installed without SA_RESTART, so a blocking waitpid() returns EINTR at once.
#pragma once

namespace pmvs {

// Installs the handler for SIGINT and SIGTERM (idempotent).
void InstallInterruptHandlers();
// Puts back the default action of SIGINT and SIGTERM (the flag keeps its value).
void RemoveInterruptHandlers();
bool InterruptRequested();
// For tests: raise the flag as a signal would.
void RequestInterrupt();
void ClearInterrupt();

}  // namespace pmvs
