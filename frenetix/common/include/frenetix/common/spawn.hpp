#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <sys/types.h>

namespace frenetix {

/// A program that could not be started (not found, not executable, out of processes).
class SpawnError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// How a child process starts.
struct SpawnRequest {
    /// argv[0] is the program: a path, or with search_path a name looked up in PATH.
    std::vector<std::string> argv;
    bool search_path = false;
    /// "NAME=value" entries; empty: the child gets our environment.
    std::vector<std::string> environment;
    int stdout_fd = -1;  ///< becomes the child's stdout (-1: ours)
    int stderr_fd = -1;  ///< becomes the child's stderr (-1: ours)
    /// The kernel kills the child (SIGKILL) when the thread that started it ends, however it
    /// ends (our process killed with SIGKILL included), so that a server we started cannot
    /// outlive us. posix_spawn has no such attribute: the child is then started with fork and
    /// execve, running only async-signal-safe calls in between (the program is looked up in PATH
    /// before the fork). Start such children from a thread that lives as long as they should.
    bool die_with_parent = false;
};

/// Starts a child process with posix_spawn, so that none of our code runs in the child between
/// fork and exec (nothing allocates there and no lock of ours can be held). The child:
/// - leads its own process group (kill(-pid, ...) reaches whatever it starts in turn), set before
///   its program runs, so a kill right after this returns already finds the group;
/// - starts with an empty signal mask and every signal at its default disposition (a SIGPIPE we
///   block or ignore for our own sockets is not passed on);
/// - inherits no descriptor of ours beyond stdin, stdout and stderr.
/// Throws SpawnError "cannot run '<argv[0]>': <reason>" when the program does not start.
[[nodiscard]] pid_t spawn_process(const SpawnRequest& request);

}  // namespace frenetix
