// Running SUMO's tools from the converters: a child process with its output in a log file.
#include "tool_run.hpp"

#include <cerrno>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <frenetix/common/spawn.hpp>

namespace frenetix::sim {

namespace fs = std::filesystem;

int run_tool(const std::vector<std::string>& argv, const fs::path& log) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw std::runtime_error(log.string() + ": cannot be written");
    SpawnRequest r;
    r.argv = argv;
    r.search_path = true;
    r.stdout_fd = r.stderr_fd = fd;
    pid_t pid = -1;
    try {
        pid = spawn_process(r);
    } catch (...) {
        ::close(fd);
        throw;
    }
    ::close(fd);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace frenetix::sim
