// SIGINT and SIGTERM: a stop flag that the runs poll once per tick (RunOptions::stop), so that
// an interrupted run stops at the end of a tick, removes its temporary files and exits 130/143.
#pragma once

#include <atomic>

namespace mm::cli {

/// Installs the handlers (main(), before anything is written). The first SIGINT or SIGTERM
/// sets the flag and restores the default action of both, so a second Ctrl-C kills at once
/// (for a user who does not want to wait for the end of a tick or a render; it may leave a
/// hidden .<name>.tmp-<pid>-<n> folder, which the next run of that name removes).
void InstallInterruptHandlers();

/// The flag the handlers set: pass it as RunOptions::stop.
const std::atomic<bool>* StopFlag();

/// Whether a signal arrived, which one (SIGINT, SIGTERM; 0 none), its name ("SIGTERM") and the
/// exit code that reports it (128 + the signal number, as a shell does: 130, 143).
bool Interrupted();
int StopSignal();
const char* StopSignalName();
int InterruptExitCode();

}  // namespace mm::cli
