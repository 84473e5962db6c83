#pragma once
// SIGINT and SIGTERM as a request to stop: the handler only records the signal; the run loop
// polls stop_requested() after every step, writes a checkpoint and returns (issue 9). The
// handler is installed with SA_RESETHAND, so a second signal ends the process at once (the
// checkpoint being written is then not renamed into place and the previous one stays).
namespace sph {

void install_stop_handlers();
bool stop_requested();
int stop_signal();               // the signal received, 0 if none
const char* stop_signal_name();  // "SIGINT", "SIGTERM" or ""

}  // namespace sph
