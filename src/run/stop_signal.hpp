// Stopping a run from outside: SIGINT and SIGTERM ask the running loop to finish its step, checkpoint and
// return; a second signal stops the process at once.
#pragma once

namespace wavesph {

// From now on SIGINT and SIGTERM set the stop signal instead of killing the process (the first time).
void install_stop_handlers();

// The signal that asked the run to stop, or 0.
int stop_signal();

}  // namespace wavesph
