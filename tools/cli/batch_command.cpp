// `frenetix batch`: many scenarios, several at once, each in its own `frenetix plan` process so
// that a crash or a hang cannot take the batch down; summary.csv grows as results come in and lets
// a re-run resume.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "batch_util.hpp"
#include "commands.hpp"

namespace frenetix::cli {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// How long past its budget share a scenario may run before it is killed: the planning cycle
/// that is running when the share ends finishes first (the slowest seen takes a few seconds).
constexpr double kBudgetGraceS = 10.0;

namespace {

struct Job {
    pid_t pid = -1;
    int out_fd = -1;
    std::string output;
    fs::path file;
    fs::path log;
    Clock::time_point started;
    double limit_s = 0.0;  ///< killed after this long
    bool timed_out = false;
};

const char* const kHeader =
    "file,benchmark_id,status,valid,TR1,jerk_lon,steering_rate,distance_obstacles,lane_center,"
    "steps,cycle_ms_median,cycle_ms_max,min_clearance_m,seconds,message";

std::string last_line_of(const fs::path& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line)) {
        if (!line.empty())
            last = line;
    }
    return last;
}

/// One CSV row from the child's JSON line, or from how it ended when there is none.
std::string summary_row(const Job& j, int wait_status, double seconds, bool& valid) {
    const std::string json = last_json_line(j.output);
    std::vector<std::string> f(15);
    f[0] = j.file.string();
    valid = false;
    if (!json.empty()) {
        f[1] = json_field(json, "benchmark_id");
        f[2] = json_field(json, "status");
        f[3] = json_field(json, "valid");
        valid = f[3] == "true";
        const char* keys[] = {
            "TR1",   "jerk_lon",        "steering_rate", "distance_obstacles", "lane_center",
            "steps", "cycle_ms_median", "cycle_ms_max",  "min_clearance_m"};
        for (int k = 0; k < 9; ++k)
            f[static_cast<std::size_t>(4 + k)] = json_field(json, keys[k]);
        f[14] = json_field(json, "message");
    } else if (j.timed_out) {
        f[2] = "timeout";
        f[14] = "no result within the time limit; the process was killed";
    } else if (WIFSIGNALED(wait_status)) {
        f[2] = "crash";
        f[14] = "killed by signal " + std::to_string(WTERMSIG(wait_status)) + " (" +
                strsignal(WTERMSIG(wait_status)) + ")";
    } else {
        f[2] = "input_error";
        f[14] = last_line_of(j.log);
        if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 127) {
            f[2] = "crash";  // the child's exec failed: nothing was planned
            f[14] = "could not start the planner process (exit 127)";
        } else if (f[14].empty() && WIFEXITED(wait_status)) {
            f[14] = "exited with status " + std::to_string(WEXITSTATUS(wait_status)) +
                    " without a result line or a log";
        }
    }
    if (!json.empty() && WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 2 && f[14].empty()) {
        f[14] = last_line_of(j.log);  // e.g. simulate's SUMO failure
    }
    for (auto& x : f)
        if (x == "null")
            x.clear();
    std::ostringstream os;
    os.precision(3);
    os << std::fixed << seconds;
    f[13] = os.str();
    std::string row;
    for (std::size_t i = 0; i < f.size(); ++i)
        row += (i ? "," : "") + csv_field(f[i]);
    return row;
}

std::string format_duration(double s) {
    const long t = static_cast<long>(s + 0.5);
    std::ostringstream os;
    if (t >= 3600)
        os << t / 3600 << "h";
    if (t >= 60)
        os << (t / 60) % 60 << "m";
    os << t % 60 << "s";
    return os.str();
}

}  // namespace

void add_batch_command(CLI::App& app, Action& action) {
    auto paths = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    auto jobs = std::make_shared<int>(2);
    auto timeout = std::make_shared<double>(600.0);
    auto config = std::make_shared<std::string>();
    auto threads = std::make_shared<int>(1);
    auto budget = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand(
        "batch",
        "Plan many scenarios (files, or folders searched recursively for scenario XML; a folder "
        "with a .sumo.cfg and a .cr.xml is an interactive scenario and is co-simulated with "
        "SUMO). Each scenario runs as its own `frenetix plan` (or `frenetix simulate`) process "
        "writing into DIR/<name>/, JOBS at a time, killed after the time limit. DIR/summary.csv "
        "gets one row per scenario as it finishes:\n"
        "  file,benchmark_id,status,valid,TR1,jerk_lon,steering_rate,distance_obstacles,"
        "lane_center,steps,cycle_ms_median,cycle_ms_max,min_clearance_m,seconds,message\n"
        "status is plan's, or timeout, crash, input_error. Scenarios already in summary.csv are "
        "skipped (resume). Progress on stderr. Exit 0 when every scenario is valid, 1 otherwise, "
        "2 on usage error.");
    cmd->add_option("PATH", *paths, "scenario files or folders")->required();
    cmd->add_option("--out", *out, "output folder")->required();
    cmd->add_option("--jobs", *jobs, "scenarios at once")->capture_default_str();
    cmd->add_option("--timeout", *timeout, "seconds per scenario")->capture_default_str();
    cmd->add_option("--config", *config, "planner YAML passed to plan");
    cmd->add_option("--threads", *threads, "evaluator threads per scenario")->capture_default_str();
    cmd->add_option("--budget", *budget,
                    "wall time for the whole batch (6h, 90m, 1h30m, 45s, or seconds): scenarios "
                    "run cheapest first (smallest file), each with a fair share of what is left "
                    "(left x JOBS / scenarios not finished) as plan's --time-limit, so that a "
                    "scenario reaching it still writes its best solution so far; once the budget "
                    "is used up no scenario starts (status budget)");
    cmd->callback([&action, paths, out, jobs, timeout, config, threads, budget] {
        action = [paths, out, jobs, timeout, config, threads, budget] {
            if (*jobs < 1 || *timeout <= 0.0 || *threads < 1)
                throw std::invalid_argument("--jobs, --timeout and --threads must be positive");
            const bool budgeted = !budget->empty();
            const double budget_s = budgeted ? parse_duration(*budget) : 0.0;
            const fs::path dir(*out);
            fs::create_directories(dir);
            const fs::path csv = dir / "summary.csv";
            std::set<std::string> done;
            if (fs::exists(csv)) {
                std::ifstream in(csv);
                std::string line;
                std::getline(in, line);
                if (line != kHeader)
                    throw std::invalid_argument(csv.string() + ": not a frenetix batch summary");
                while (std::getline(in, line)) {
                    if (!line.empty())
                        done.insert(csv_first_field(line));
                }
            }
            std::vector<fs::path> todo;
            std::size_t total = 0;
            for (const auto& f : find_scenarios(*paths)) {
                ++total;
                if (!done.contains(f.string()))
                    todo.push_back(f);
            }
            if (budgeted) {
                std::stable_sort(todo.begin(), todo.end(),
                                 [](const fs::path& a, const fs::path& b) {
                                     return scenario_size(a) < scenario_size(b);
                                 });
            }
            std::ofstream summary(csv, std::ios::app);
            if (done.empty() && fs::file_size(csv) == 0)
                summary << kHeader << "\n" << std::flush;
            // The program run per scenario: this one, or FRENETIX_PLAN_BINARY (tests use it to
            // make a child that cannot start).
            const char* override_binary = std::getenv("FRENETIX_PLAN_BINARY");
            const fs::path self = override_binary != nullptr ? fs::path(override_binary)
                                                             : fs::read_symlink("/proc/self/exe");
            std::size_t finished = total - todo.size(), solved = 0, next = 0;
            bool all_valid = true;
            const auto batch_start = Clock::now();
            std::size_t finished_here = 0;
            std::vector<Job> running;
            const bool tty = isatty(STDERR_FILENO) != 0;
            auto progress = [&] {
                const double el = std::chrono::duration<double>(Clock::now() - batch_start).count();
                const std::size_t left = total - finished;
                const double eta = finished_here ? el / finished_here * left : 0.0;
                const int width = 30;
                const int fill =
                    total ? static_cast<int>(width * std::min(finished, total) / total) : width;
                std::cerr << (tty ? "\r" : "") << "[" << std::string(fill, '=')
                          << std::string(width - fill, ' ') << "] " << finished << "/" << total
                          << " solved " << solved << " ETA " << format_duration(eta)
                          << (tty ? "   " : "\n") << std::flush;
            };
            progress();
            while (next < todo.size() || !running.empty()) {
                while (next < todo.size() && running.size() < static_cast<std::size_t>(*jobs)) {
                    Job j;
                    j.limit_s = *timeout;
                    std::optional<double> share;
                    if (budgeted) {
                        const double left =
                            budget_s -
                            std::chrono::duration<double>(Clock::now() - batch_start).count();
                        if (left <= 0.0) {
                            // The budget is used up: the rest is recorded, not started.
                            for (; next < todo.size(); ++next) {
                                summary << csv_field(todo[next].string())
                                        << ",,budget,false,,,,,,,,,,0.000,"
                                        << csv_field("not started: the time budget of " + *budget +
                                                     " was used up")
                                        << "\n";
                                ++finished;
                                all_valid = false;
                            }
                            summary << std::flush;
                            progress();
                            break;
                        }
                        const double unfinished =
                            static_cast<double>(todo.size() - next + running.size());
                        share = left * static_cast<double>(*jobs) / unfinished;
                        share = std::min(*share, left);
                        // A cycle that is running when the share ends still finishes.
                        j.limit_s = std::min(*timeout, *share + kBudgetGraceS);
                    }
                    j.file = todo[next++];
                    const bool interactive = is_interactive(j.file);
                    const fs::path name = j.file.filename().empty()
                                              ? j.file.parent_path().filename()
                                              : j.file.filename();
                    const fs::path sub = dir / (interactive ? name : j.file.stem());
                    fs::create_directories(sub);
                    j.log = sub / (interactive ? "simulate.log" : "plan.log");
                    std::vector<std::string> args = {self.string(),
                                                     interactive ? "simulate" : "plan",
                                                     j.file.string(),
                                                     "--out",
                                                     sub.string(),
                                                     "--threads",
                                                     std::to_string(*threads)};
                    if (!config->empty()) {
                        args.push_back("--config");
                        args.push_back(*config);
                    }
                    if (share && !interactive) {
                        args.push_back("--time-limit");
                        args.push_back(std::to_string(*share));
                    }
                    j.pid = spawn_child(args, j.log, j.out_fd);
                    j.started = Clock::now();
                    running.push_back(std::move(j));
                }
                std::vector<pollfd> fds;
                for (const auto& j : running)
                    fds.push_back({j.out_fd, POLLIN, 0});
                ::poll(fds.data(), fds.size(), 200);
                for (std::size_t k = 0; k < running.size();) {
                    Job& j = running[k];
                    drain(j.out_fd, j.output);
                    int status = 0;
                    const pid_t r = ::waitpid(j.pid, &status, WNOHANG);
                    const double secs =
                        std::chrono::duration<double>(Clock::now() - j.started).count();
                    if (r == 0) {
                        if (secs > j.limit_s && !j.timed_out) {
                            j.timed_out = true;
                            ::kill(-j.pid, SIGKILL);  // the child leads its own process group
                        }
                        ++k;
                        continue;
                    }
                    drain(j.out_fd, j.output);
                    ::close(j.out_fd);
                    bool valid = false;
                    summary << summary_row(j, status, secs, valid) << "\n" << std::flush;
                    solved += valid ? 1 : 0;
                    all_valid = all_valid && valid;
                    ++finished;
                    ++finished_here;
                    running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
                    progress();
                }
            }
            if (tty)
                std::cerr << "\n";
            std::cout << csv.string() << "\n";
            return all_valid ? kExitOk : kExitFailure;
        };
    });
}

}  // namespace frenetix::cli
