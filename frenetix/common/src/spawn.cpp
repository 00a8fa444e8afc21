#include <cerrno>
#include <csignal>
#include <cstring>

#include <spawn.h>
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

}  // namespace

pid_t spawn_process(const SpawnRequest& r) {
    if (r.argv.empty())
        fail(r, EINVAL);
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
