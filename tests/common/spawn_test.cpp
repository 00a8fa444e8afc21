// spawn_process: own process group, clean signal state, no leaked descriptors, the environment
// asked for, and a clear error for a program that does not start.
#include <csignal>
#include <cstdio>
#include <string>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <frenetix/common/spawn.hpp>

namespace frenetix {
namespace {

/// Runs `script` under /bin/sh with stdout into a pipe; returns what it printed and its status.
std::string run_shell(const std::string& script, int& status,
                      const std::vector<std::string>& env = {}) {
    int fd[2];
    EXPECT_EQ(::pipe2(fd, O_CLOEXEC), 0);
    SpawnRequest r;
    r.argv = {"/bin/sh", "-c", script};
    r.environment = env;
    r.stdout_fd = fd[1];
    const pid_t pid = spawn_process(r);
    ::close(fd[1]);
    EXPECT_EQ(::getpgid(pid), pid) << "the child leads its own group right away";
    std::string out;
    char buf[256];
    for (ssize_t n; (n = ::read(fd[0], buf, sizeof buf)) > 0;)
        out.append(buf, static_cast<std::size_t>(n));
    ::close(fd[0]);
    EXPECT_EQ(::waitpid(pid, &status, 0), pid);
    return out;
}

TEST(Spawn, ChildLeadsItsOwnProcessGroupAndWritesToTheGivenDescriptor) {
    int status = 0;
    const std::string out = run_shell("ps -o pgid= -p $$ | tr -d ' '; echo $$; exit 3", status);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3);
    const auto nl = out.find('\n');
    ASSERT_NE(nl, std::string::npos) << out;
    EXPECT_EQ(out.substr(0, nl) + "\n", out.substr(nl + 1)) << "pgid == pid";
}

TEST(Spawn, SignalMaskAndDispositionsAreNotInherited) {
    sigset_t pipe, old;
    sigemptyset(&pipe);
    sigaddset(&pipe, SIGPIPE);
    ASSERT_EQ(pthread_sigmask(SIG_BLOCK, &pipe, &old), 0);
    const auto previous = std::signal(SIGUSR1, SIG_IGN);
    int status = 0;
    const std::string out =
        run_shell("grep -E '^Sig(Blk|Ign):' /proc/self/status | tr -d '\\t'", status);
    std::signal(SIGUSR1, previous);
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    // The masks as /proc prints them: bit n-1 stands for signal n.
    const auto mask = [&](const std::string& key) {
        const auto at = out.find(key + ":");
        return at == std::string::npos ? ~0ULL
                                       : std::stoull(out.substr(at + key.size() + 1), nullptr, 16);
    };
    EXPECT_EQ(mask("SigBlk"), 0ULL) << out;
    EXPECT_EQ(mask("SigIgn") & (1ULL << (SIGUSR1 - 1)), 0ULL) << out;
    EXPECT_EQ(mask("SigIgn") & (1ULL << (SIGPIPE - 1)), 0ULL) << out;
}

TEST(Spawn, NoDescriptorOfOursLeaksIntoTheChild) {
    const int leaky = ::open("/dev/null", O_RDONLY);  // deliberately without O_CLOEXEC
    ASSERT_GE(leaky, 3);
    int status = 0;
    const std::string out = run_shell(
        "test -e /proc/$$/fd/" + std::to_string(leaky) + " && echo leaked || echo clean", status);
    ::close(leaky);
    EXPECT_EQ(out, "clean\n");
}

TEST(Spawn, GivenEnvironmentReplacesOurs) {
    ::setenv("FRENETIX_SPAWN_TEST_OURS", "1", 1);
    int status = 0;
    const std::string out =
        run_shell("echo \"$FRENETIX_SPAWN_TEST_GIVEN/${FRENETIX_SPAWN_TEST_OURS:-unset}\"", status,
                  {"FRENETIX_SPAWN_TEST_GIVEN=yes"});
    EXPECT_EQ(out, "yes/unset\n");
    EXPECT_EQ(run_shell("echo ${FRENETIX_SPAWN_TEST_OURS:-unset}", status), "1\n");
    ::unsetenv("FRENETIX_SPAWN_TEST_OURS");
}

TEST(Spawn, AProgramThatDoesNotStartIsAnErrorNamingIt) {
    SpawnRequest r;
    r.argv = {"/nonexistent/program", "x"};
    try {
        (void)spawn_process(r);
        FAIL() << "spawned a missing program";
    } catch (const SpawnError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot run '/nonexistent/program': No such file or directory");
    }
    r.argv = {"frenetix-no-such-program-on-path"};
    r.search_path = true;
    EXPECT_THROW((void)spawn_process(r), SpawnError);
    r.argv.clear();
    EXPECT_THROW((void)spawn_process(r), SpawnError);
}

}  // namespace
}  // namespace frenetix
