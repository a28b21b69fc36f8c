// SIGINT and SIGTERM during a run: the handler only sets a flag; the loop sees it at the next
// frame, flushes its logs and writes summary.json with status "interrupted".
#pragma once

namespace pmvs {

// Installs the handlers (idempotent).
void InstallInterruptHandlers();
bool InterruptRequested();
// For tests: raise the flag as a signal would.
void RequestInterrupt();
void ClearInterrupt();

}  // namespace pmvs
