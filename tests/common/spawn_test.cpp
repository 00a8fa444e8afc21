// spawn_process: own process group, clean signal state, no leaked descriptors, the environment
// asked for, and a clear error for a program that does not start, both with posix_spawn and with
// fork + execve for a child that dies with its parent.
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
                      const std::vector<std::string>& env = {}, bool die_with_parent = false) {
    int fd[2];
    EXPECT_EQ(::pipe2(fd, O_CLOEXEC), 0);
    SpawnRequest r;
    r.argv = {"/bin/sh", "-c", script};
    r.environment = env;
    r.stdout_fd = fd[1];
    r.die_with_parent = die_with_parent;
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

/// Both ways of starting a child (posix_spawn, and fork + execve for die_with_parent) must give
/// it the same start.
class SpawnEitherWay : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Spawn, SpawnEitherWay, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& way) {
                             return way.param ? std::string("DyingWithParent")
                                              : std::string("PosixSpawn");
                         });

TEST_P(SpawnEitherWay, ChildLeadsItsOwnProcessGroupAndWritesToTheGivenDescriptor) {
    int status = 0;
    const std::string out =
        run_shell("ps -o pgid= -p $$ | tr -d ' '; echo $$; exit 3", status, {}, GetParam());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3);
    const auto nl = out.find('\n');
    ASSERT_NE(nl, std::string::npos) << out;
    EXPECT_EQ(out.substr(0, nl) + "\n", out.substr(nl + 1)) << "pgid == pid";
}

TEST_P(SpawnEitherWay, SignalMaskAndDispositionsAreNotInherited) {
    sigset_t pipe, old;
    sigemptyset(&pipe);
    sigaddset(&pipe, SIGPIPE);
    ASSERT_EQ(pthread_sigmask(SIG_BLOCK, &pipe, &old), 0);
    const auto previous = std::signal(SIGUSR1, SIG_IGN);
    int status = 0;
    const std::string out = run_shell("grep -E '^Sig(Blk|Ign):' /proc/self/status | tr -d '\\t'",
                                      status, {}, GetParam());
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

TEST_P(SpawnEitherWay, NoDescriptorOfOursLeaksIntoTheChild) {
    const int leaky = ::open("/dev/null", O_RDONLY);  // deliberately without O_CLOEXEC
    ASSERT_GE(leaky, 3);
    int status = 0;
    const std::string out =
        run_shell("test -e /proc/$$/fd/" + std::to_string(leaky) + " && echo leaked || echo clean",
                  status, {}, GetParam());
    ::close(leaky);
    EXPECT_EQ(out, "clean\n");
}

TEST_P(SpawnEitherWay, GivenEnvironmentReplacesOurs) {
    ::setenv("FRENETIX_SPAWN_TEST_OURS", "1", 1);
    int status = 0;
    const std::string out =
        run_shell("echo \"$FRENETIX_SPAWN_TEST_GIVEN/${FRENETIX_SPAWN_TEST_OURS:-unset}\"", status,
                  {"FRENETIX_SPAWN_TEST_GIVEN=yes"}, GetParam());
    EXPECT_EQ(out, "yes/unset\n");
    EXPECT_EQ(run_shell("echo ${FRENETIX_SPAWN_TEST_OURS:-unset}", status, {}, GetParam()), "1\n");
    ::unsetenv("FRENETIX_SPAWN_TEST_OURS");
}

TEST_P(SpawnEitherWay, AProgramThatDoesNotStartIsAnErrorNamingIt) {
    SpawnRequest r;
    r.die_with_parent = GetParam();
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

/// Whether process `pid` is gone (or a zombie nobody reaped yet: it runs no more).
bool gone(pid_t pid) {
    std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
    if (f == nullptr)
        return true;
    char state = '?';
    const int read = std::fscanf(f, "%*d (%*[^)]) %c", &state);
    std::fclose(f);
    return read == 1 && (state == 'Z' || state == 'X');
}

// A parent killed with SIGKILL (nothing of it runs any more) takes a die_with_parent child with
// it; a posix_spawn child lives on. The parent is a forked copy of this test, killed at once.
TEST(Spawn, ADyingWithParentChildEndsWithItsParentKilledBySigkill) {
    for (const bool dying : {true, false}) {
        int fd[2];
        ASSERT_EQ(::pipe(fd), 0);
        const pid_t parent = ::fork();
        ASSERT_GE(parent, 0);
        if (parent == 0) {
            ::close(fd[0]);
            SpawnRequest r;
            r.argv = {"/bin/sleep", "30"};
            r.die_with_parent = dying;
            const pid_t child = spawn_process(r);
            (void)!::write(fd[1], &child, sizeof child);
            ::pause();
            ::_exit(0);
        }
        ::close(fd[1]);
        pid_t child = -1;
        ASSERT_EQ(::read(fd[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
        ::close(fd[0]);
        ASSERT_FALSE(gone(child));
        ::kill(parent, SIGKILL);
        ::waitpid(parent, nullptr, 0);
        bool ended = false;
        for (int i = 0; i < (dying ? 200 : 50) && !ended; ++i) {  // 2 s to end, 0.5 s to live
            ended = gone(child);
            if (!ended)
                ::usleep(10000);
        }
        EXPECT_EQ(ended, dying) << (dying ? "die_with_parent" : "posix_spawn");
        ::kill(child, SIGKILL);  // the posix_spawn one
    }
}

}  // namespace
}  // namespace frenetix
