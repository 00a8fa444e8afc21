#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <frenetix/common/spawn.hpp>

extern char** environ;

namespace frenetix {

namespace {

/// Owns the posix_spawn attribute and file-action objects for one call.
class SpawnSetup {
  public:
    SpawnSetup() {
        ::posix_spawnattr_init(&attr_);
        ::posix_spawn_file_actions_init(&actions_);
    }
    ~SpawnSetup() {
        ::posix_spawn_file_actions_destroy(&actions_);
        ::posix_spawnattr_destroy(&attr_);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;
    posix_spawnattr_t attr_{};
    posix_spawn_file_actions_t actions_{};
};

std::vector<char*> pointers(const std::vector<std::string>& strings) {
    std::vector<char*> out;
    out.reserve(strings.size() + 1);
    for (const auto& s : strings)
        out.push_back(const_cast<char*>(s.c_str()));  // exec's signature; nothing writes to them
    out.push_back(nullptr);
    return out;
}

[[noreturn]] void fail(const SpawnRequest& r, int error) {
    throw SpawnError("cannot run '" + (r.argv.empty() ? std::string() : r.argv.front()) +
                     "': " + std::strerror(error));
}

/// argv[0] itself, or with search_path (and no slash in it) its first executable match in PATH.
std::string program_path(const SpawnRequest& r) {
    const std::string& name = r.argv.front();
    if (!r.search_path || name.find('/') != std::string::npos)
        return name;
    const char* path = std::getenv("PATH");
    const std::string dirs =
        path != nullptr && *path != '\0' ? path : "/usr/local/bin:/usr/bin:/bin";
    for (std::size_t at = 0; at <= dirs.size();) {
        const std::size_t end = std::min(dirs.find(':', at), dirs.size());
        const std::string dir = end > at ? dirs.substr(at, end - at) : ".";
        const std::string candidate = dir + "/" + name;
        if (::access(candidate.c_str(), X_OK) == 0)
            return candidate;
        at = end + 1;
    }
    fail(r, ENOENT);
}

/// The child's side of spawn_dying_with_parent: only async-signal-safe calls (another thread of
/// ours may have held a lock at the fork). A failure is reported as errno through `report`.
[[noreturn]] void become(const char* program, char* const* argv, char* const* env,
                         const SpawnRequest& r, pid_t parent, int report) {
    auto die = [report](int error) {
        (void)!::write(report, &error, sizeof error);
        ::_exit(127);
    };
    if (::setpgid(0, 0) != 0)
        die(errno);
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    for (int sig = 1; sig < NSIG; ++sig)
        ::sigaction(sig, &default_action, nullptr);  // fails harmlessly for SIGKILL and SIGSTOP
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0)
        die(errno);
    if (::getppid() != parent)
        die(ESRCH);  // the parent died before the line above: nobody is left to kill us
    if (r.stdout_fd >= 0 && ::dup2(r.stdout_fd, STDOUT_FILENO) < 0)
        die(errno);
    if (r.stderr_fd >= 0 && ::dup2(r.stderr_fd, STDERR_FILENO) < 0)
        die(errno);
    // Every descriptor above stderr closed but the report pipe (close-on-exec itself).
    if (report > 3)
        ::close_range(3, static_cast<unsigned>(report) - 1, 0);
    ::close_range(static_cast<unsigned>(report) + 1, ~0U, 0);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execve(program, argv, env);
    die(errno);
    ::_exit(127);  // not reached (die exits): for the compiler
}

pid_t spawn_dying_with_parent(const SpawnRequest& r) {
    const std::string program = program_path(r);
    const std::vector<char*> argv = pointers(r.argv);
    const std::vector<char*> envp = pointers(r.environment);
    char* const* env = r.environment.empty() ? environ : envp.data();
    int report[2];
    if (::pipe2(report, O_CLOEXEC) != 0)
        fail(r, errno);
    // Signals blocked over the fork: no handler of ours runs in the child before it resets them.
    sigset_t all, old;
    sigfillset(&all);
    ::pthread_sigmask(SIG_SETMASK, &all, &old);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0)
        become(program.c_str(), argv.data(), env, r, parent, report[1]);
    const int fork_error = errno;
    ::pthread_sigmask(SIG_SETMASK, &old, nullptr);
    ::close(report[1]);
    if (pid < 0) {
        ::close(report[0]);
        fail(r, fork_error);
    }
    // The pipe closes at the exec (nothing read) or carries the child's errno.
    int error = 0;
    ssize_t n = 0;
    do {
        n = ::read(report[0], &error, sizeof error);
    } while (n < 0 && errno == EINTR);
    ::close(report[0]);
    if (n == static_cast<ssize_t>(sizeof error)) {
        ::waitpid(pid, nullptr, 0);
        fail(r, error);
    }
    return pid;
}

}  // namespace

pid_t spawn_process(const SpawnRequest& r) {
    if (r.argv.empty())
        fail(r, EINVAL);
    if (r.die_with_parent)
        return spawn_dying_with_parent(r);
    SpawnSetup s;
    sigset_t none, all;
    sigemptyset(&none);
    sigfillset(&all);
    int rc = ::posix_spawnattr_setflags(
        &s.attr_, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    rc = rc != 0 ? rc : ::posix_spawnattr_setpgroup(&s.attr_, 0);
    rc = rc != 0 ? rc : ::posix_spawnattr_setsigmask(&s.attr_, &none);
    rc = rc != 0 ? rc : ::posix_spawnattr_setsigdefault(&s.attr_, &all);
    if (rc == 0 && r.stdout_fd >= 0)
        rc = ::posix_spawn_file_actions_adddup2(&s.actions_, r.stdout_fd, STDOUT_FILENO);
    if (rc == 0 && r.stderr_fd >= 0)
        rc = ::posix_spawn_file_actions_adddup2(&s.actions_, r.stderr_fd, STDERR_FILENO);
    // After the dup2s: descriptors we opened without O_CLOEXEC (sockets, pipes) stay ours.
    rc = rc != 0 ? rc : ::posix_spawn_file_actions_addclosefrom_np(&s.actions_, 3);
    if (rc != 0)
        fail(r, rc);
    const std::vector<char*> argv = pointers(r.argv);
    const std::vector<char*> envp = pointers(r.environment);
    char* const* env = r.environment.empty() ? environ : envp.data();
    pid_t pid = -1;
    rc = r.search_path ? ::posix_spawnp(&pid, argv[0], &s.actions_, &s.attr_, argv.data(), env)
                       : ::posix_spawn(&pid, argv[0], &s.actions_, &s.attr_, argv.data(), env);
    if (rc != 0)
        fail(r, rc);
    return pid;
}

}  // namespace frenetix
