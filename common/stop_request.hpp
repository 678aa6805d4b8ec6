#pragma once
// SIGINT and SIGTERM as a request to stop at the next safe point instead of an immediate death:
// a long run finishes its iteration, writes a checkpoint and exits. A second signal of either
// kind ends the process at once (the default action), for a user who does not want to wait.
namespace ogmp {

// Installs the handlers (idempotent).
void install_stop_request_handlers();
// The signal that asked to stop (SIGINT or SIGTERM), or 0 if none did.
int stop_requested();
// For tests: forget a request.
void clear_stop_request();

}  // namespace ogmp
