#include "batch_util.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include <frenetix/common/spawn.hpp>
#include <frenetix/sim/interactive_scenario.hpp>

namespace frenetix::cli {

namespace fs = std::filesystem;

std::string json_field(std::string_view json, std::string_view key) {
    const std::string pattern = "\"" + std::string(key) + "\": ";
    const auto at = json.find(pattern);
    if (at == std::string_view::npos)
        return {};
    std::size_t i = at + pattern.size();
    std::string out;
    if (i < json.size() && json[i] == '"') {
        for (++i; i < json.size() && json[i] != '"'; ++i) {
            if (json[i] == '\\' && i + 1 < json.size()) {
                const char e = json[++i];
                switch (e) {
                    case 'n':
                        out += '\n';
                        break;
                    case 't':
                        out += '\t';
                        break;
                    case 'r':
                        out += '\r';
                        break;
                    case 'u':
                        out += '?';
                        i += 4;
                        break;
                    default:
                        out += e;
                }
            } else {
                out += json[i];
            }
        }
        return out;
    }
    while (i < json.size() && json[i] != ',' && json[i] != '}')
        out += json[i++];
    return out;
}

std::string last_json_line(std::string_view text) {
    std::string last;
    std::size_t begin = 0;
    while (begin < text.size()) {
        auto end = text.find('\n', begin);
        if (end == std::string_view::npos)
            end = text.size();
        const auto line = text.substr(begin, end - begin);
        if (!line.empty() && line.front() == '{')
            last = std::string(line);
        begin = end + 1;
    }
    return last;
}

std::string csv_field(std::string_view v) {
    if (v.find_first_of(",\"\n\r") == std::string_view::npos)
        return std::string(v);
    std::string out = "\"";
    for (char c : v) {
        if (c == '"')
            out += '"';
        out += c;
    }
    return out + "\"";
}

std::string csv_first_field(std::string_view row) {
    if (row.empty() || row.front() != '"')
        return std::string(row.substr(0, row.find(',')));
    std::string out;
    for (std::size_t i = 1; i < row.size(); ++i) {
        if (row[i] == '"') {
            if (i + 1 < row.size() && row[i + 1] == '"') {
                out += '"';
                ++i;
                continue;
            }
            break;
        }
        out += row[i];
    }
    return out;
}

namespace {
bool ends_with(const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
bool is_scenario_file(const fs::path& p) {
    const std::string name = p.filename().string();
    if (!ends_with(name, ".xml") || name.starts_with("solution_"))
        return false;
    for (const char* sumo : {".net.xml", ".rou.xml", ".add.xml", ".sumocfg.xml"}) {
        if (ends_with(name, sumo))
            return false;
    }
    return true;
}
void collect(const fs::path& dir, std::set<fs::path>& out) {
    if (sim::is_interactive_folder(dir)) {
        out.insert(dir);
        return;
    }
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(dir))
        entries.push_back(e.path());
    for (const auto& p : entries) {
        if (fs::is_directory(p))
            collect(p, out);
        else if (fs::is_regular_file(p) && is_scenario_file(p))
            out.insert(p);
    }
}
}  // namespace

std::vector<fs::path> find_scenarios(const std::vector<std::string>& paths) {
    std::set<fs::path> out;
    for (const auto& p : paths) {
        const fs::path path(p);
        if (fs::is_directory(path)) {
            collect(fs::path(p).lexically_normal(), out);
        } else if (fs::exists(path)) {
            out.insert(path);
        } else {
            throw std::invalid_argument(p + ": no such file or folder");
        }
    }
    return {out.begin(), out.end()};
}

Shard parse_shard(std::string_view text) {
    const std::string s(text);
    const auto bad = [&] {
        return std::invalid_argument("--shard '" + s +
                                     "': expected K/N with 1 <= K <= N (e.g. 2/8)");
    };
    const auto slash = s.find('/');
    if (slash == std::string::npos)
        throw bad();
    auto whole = [&](const std::string& part) {
        if (part.empty() || part.size() > 6 ||
            !std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; }))
            throw bad();
        return std::stoi(part);
    };
    const Shard shard{whole(s.substr(0, slash)), whole(s.substr(slash + 1))};
    if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
        throw bad();
    return shard;
}

std::string scenario_name(const fs::path& p) {
    if (is_interactive(p)) {
        const fs::path clean = p.lexically_normal();
        return (clean.filename().empty() ? clean.parent_path() : clean).filename().string();
    }
    return p.stem().string();
}

int shard_of(std::string_view name, int count) {
    std::uint64_t h = 14695981039346656037ULL;  // FNV-1a offset basis
    for (const char c : name) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ULL;  // FNV prime
    }
    return static_cast<int>(h % static_cast<std::uint64_t>(count)) + 1;
}

double parse_duration(std::string_view text) {
    const std::string s(text);
    auto bad = [&] {
        return std::invalid_argument("'" + s +
                                     "' is not a duration (e.g. 6h, 90m, 1h30m, 45s or seconds)");
    };
    if (s.empty())
        throw bad();
    double total = 0.0;
    std::size_t i = 0;
    char last_unit = 0;
    while (i < s.size()) {
        std::size_t used = 0;
        double v = 0.0;
        try {
            v = std::stod(s.substr(i), &used);
        } catch (const std::exception&) {
            throw bad();
        }
        if (used == 0 || !(v >= 0.0) || s[i] == '+' || s[i] == '-' || s[i] == ' ')
            throw bad();
        i += used;
        if (i == s.size()) {
            if (last_unit != 0)  // a bare number only on its own: seconds
                throw bad();
            total = v;
            break;
        }
        const char u = s[i++];
        const double scale = u == 'h' ? 3600.0 : u == 'm' ? 60.0 : u == 's' ? 1.0 : -1.0;
        // Units in decreasing order, each at most once: h, then m, then s.
        const auto rank = [](char c) { return c == 'h' ? 0 : c == 'm' ? 1 : 2; };
        if (scale < 0.0 || (last_unit != 0 && rank(u) <= rank(last_unit)))
            throw bad();
        total += v * scale;
        last_unit = u;
    }
    if (!std::isfinite(total))
        throw bad();
    return total;
}

std::uintmax_t scenario_size(const fs::path& p) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
        for (const auto& e : fs::directory_iterator(p, ec)) {
            const std::string n = e.path().filename().string();
            if (n.size() > 7 && n.ends_with(".cr.xml"))
                return fs::file_size(e.path(), ec);
        }
        return 0;
    }
    const auto n = fs::file_size(p, ec);
    return ec ? 0 : n;
}

bool is_interactive(const fs::path& p) {
    return sim::is_interactive_folder(p);
}

pid_t spawn_child(const std::vector<std::string>& args, const fs::path& log, int& out_fd) {
    int pipe_fd[2];
    if (::pipe2(pipe_fd, O_CLOEXEC) != 0)
        throw std::system_error(errno, std::generic_category(), "pipe");
    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) {
        ::close(pipe_fd[0]);
        ::close(pipe_fd[1]);
        throw std::runtime_error(log.string() + ": " + std::strerror(errno));
    }
    SpawnRequest r;
    r.argv = args;
    // The child dies with the batch, even when the batch is killed with SIGKILL (main() asks
    // the kernel for it, PR_SET_PDEATHSIG): a killed batch leaves no planner running.
    for (char** e = environ; *e != nullptr; ++e) {
        if (std::string_view(*e).rfind(kDieWithParentVariable, 0) != 0)
            r.environment.emplace_back(*e);
    }
    r.environment.push_back(std::string(kDieWithParentVariable) + "=" + std::to_string(::getpid()));
    r.stdout_fd = pipe_fd[1];
    r.stderr_fd = log_fd;
    pid_t pid = -1;
    try {
        pid = spawn_process(r);
    } catch (...) {
        ::close(pipe_fd[0]);
        ::close(pipe_fd[1]);
        ::close(log_fd);
        throw;
    }
    ::close(pipe_fd[1]);
    ::close(log_fd);
    ::fcntl(pipe_fd[0], F_SETFL, ::fcntl(pipe_fd[0], F_GETFL) | O_NONBLOCK);
    out_fd = pipe_fd[0];
    return pid;
}

void drain(int fd, std::string& into) {
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
            into.append(buf, static_cast<std::size_t>(n));
            continue;
        }
        if (n < 0 && errno == EINTR)
            continue;
        return;
    }
}

}  // namespace frenetix::cli
