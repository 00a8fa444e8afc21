// `frenetix batch`: many scenarios, several at once, each in its own `frenetix plan` process so
// that a crash or a hang cannot take the batch down; summary.csv grows as results come in and lets
// a re-run resume.
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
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

#include <frenetix/common/spawn.hpp>
#include <frenetix/scenario/atomic_file.hpp>

#include "batch_budget.hpp"
#include "batch_util.hpp"
#include "commands.hpp"
#include "summary_table.hpp"

namespace frenetix::cli {

namespace fs = std::filesystem;

namespace {

struct Job {
    pid_t pid = -1;
    int out_fd = -1;
    std::string output;
    fs::path file;
    fs::path log;
    double started = 0.0;  ///< the batch clock's reading
    double limit_s = 0.0;  ///< killed after this long
    bool timed_out = false;
    std::string start_error;  ///< why the child process did not start (no pid then)
};

const std::string kHeader(kSummaryHeader);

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
    } else if (!j.start_error.empty()) {
        f[2] = "crash";  // nothing was planned
        f[14] = "could not start the planner process: " + j.start_error;
    } else if (j.timed_out) {
        f[2] = "timeout";
        f[14] = "no result within the time limit; the process was killed";
    } else if (WIFSIGNALED(wait_status)) {
        f[2] = "crash";
        f[14] = "killed by signal " + std::to_string(WTERMSIG(wait_status)) + " (" +
                strsignal(WTERMSIG(wait_status)) + ")";
    } else {
        const bool internal =
            WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == kExitInternalError;
        f[2] = internal ? "internal_error" : "input_error";
        f[14] = last_line_of(j.log);
        if (f[14].empty() && WIFEXITED(wait_status)) {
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

struct BatchOptions {
    std::vector<std::string> paths;
    std::string out;
    int jobs = 2;
    double timeout = 600.0;
    std::string config;
    int threads = 1;
    std::string budget;  ///< empty: none
    std::string shard;   ///< "K/N"; empty: all
    bool dry_run = false;
};

/// A batch killed while appending a row leaves it cut short: the cut row is dropped (its
/// scenario runs again), so every row of summary.csv is whole.
void drop_partial_row(const fs::path& csv) {
    std::ifstream in(csv, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    if (text.empty() || text.back() == '\n')
        return;
    const auto cut = text.find_last_of('\n');
    fs::resize_file(csv, cut == std::string::npos ? 0 : cut + 1);
}

/// Temporaries of solution and picture files a killed child was writing (the atomic writer's
/// "<file>.tmp<pid>"): never a partial file left beside the finished ones.
void remove_temporaries(const fs::path& dir) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.path().filename().string().find(".tmp") != std::string::npos)
            fs::remove(e.path(), ec);
    }
}

/// One `frenetix batch` run: the scenarios still to do, the children running, summary.csv.
class BatchRun {
  public:
    explicit BatchRun(const BatchOptions& o);
    int run();

  private:
    void read_done();     ///< scenarios summary.csv already has (resume)
    void collect_todo();  ///< the rest, cheapest first with a budget
    /// DIR/scenarios.txt: "shard K/N" and every scenario of this batch (done or not), for
    /// `frenetix summary` to tell a complete shard from one cut short.
    void write_scenario_list() const;
    void start_jobs();        ///< up to --jobs children
    void start(Job j);        ///< one child, or its crash row when it cannot start
    void record_unstarted();  ///< the budget is used up: the rest gets budget rows
    void reap();              ///< waits up to 200 ms, writes the rows of finished children
    void finish(Job& j, int wait_status);
    [[nodiscard]] std::vector<std::string> child_arguments(const Job& j, const fs::path& sub,
                                                           std::optional<double> share) const;
    void progress() const;

    BatchOptions o_;
    Shard shard_;
    BatchBudget budget_;
    fs::path dir_, csv_, self_;
    std::set<std::string> done_;
    std::vector<fs::path> mine_;  ///< every scenario of this batch (its shard)
    std::vector<fs::path> todo_;
    std::size_t total_ = 0, next_ = 0, finished_ = 0, finished_here_ = 0, solved_ = 0;
    bool all_valid_ = true;
    std::vector<Job> running_;
    std::ofstream summary_;
    bool tty_ = isatty(STDERR_FILENO) != 0;
};

std::optional<double> budget_of(const BatchOptions& o) {
    if (o.jobs < 1 || o.timeout <= 0.0 || o.threads < 1)
        throw std::invalid_argument("--jobs, --timeout and --threads must be positive");
    return o.budget.empty() ? std::nullopt : std::optional<double>(parse_duration(o.budget));
}

BatchRun::BatchRun(const BatchOptions& o)
    : o_(o), budget_(budget_of(o), o.timeout, o.jobs, steady_seconds) {
    if (!o_.shard.empty())
        shard_ = parse_shard(o_.shard);
    dir_ = o_.out;
    if (!o_.dry_run)
        fs::create_directories(dir_);
    csv_ = dir_ / "summary.csv";
    // The program run per scenario: this one, or FRENETIX_PLAN_BINARY (tests use it to make a
    // child that cannot start).
    const char* override_binary = std::getenv("FRENETIX_PLAN_BINARY");
    self_ =
        override_binary != nullptr ? fs::path(override_binary) : fs::read_symlink("/proc/self/exe");
}

void BatchRun::read_done() {
    if (!fs::exists(csv_))
        return;
    drop_partial_row(csv_);
    std::ifstream in(csv_);
    std::string line;
    std::getline(in, line);
    if (line != kHeader)
        throw std::invalid_argument(csv_.string() + ": not a frenetix batch summary");
    while (std::getline(in, line)) {
        if (!line.empty())
            done_.insert(csv_first_field(line));
    }
}

void BatchRun::write_scenario_list() const {
    std::string text =
        "shard " + std::to_string(shard_.index) + "/" + std::to_string(shard_.count) + "\n";
    for (const auto& f : mine_)
        text += f.string() + "\n";
    write_file_atomically(dir_ / "scenarios.txt", text);
}

void BatchRun::collect_todo() {
    for (const auto& f : find_scenarios(o_.paths)) {
        if (shard_.count > 1 && shard_of(scenario_name(f), shard_.count) != shard_.index)
            continue;
        mine_.push_back(f);
        ++total_;
        if (!done_.contains(f.string()))
            todo_.push_back(f);
    }
    if (!o_.budget.empty()) {
        std::stable_sort(todo_.begin(), todo_.end(), [](const fs::path& a, const fs::path& b) {
            return scenario_size(a) < scenario_size(b);
        });
    }
    finished_ = total_ - todo_.size();
}

int BatchRun::run() {
    if (o_.dry_run) {
        collect_todo();
        for (const auto& f : todo_)
            std::cout << f.string() << "\n";
        return kExitOk;
    }
    read_done();
    collect_todo();
    write_scenario_list();
    summary_.open(csv_, std::ios::app);
    if (done_.empty() && fs::file_size(csv_) == 0)
        summary_ << kHeader << "\n" << std::flush;
    progress();
    while (next_ < todo_.size() || !running_.empty()) {
        start_jobs();
        reap();
    }
    if (tty_)
        std::cerr << "\n";
    std::cout << csv_.string() << "\n";
    return all_valid_ ? kExitOk : kExitFailure;
}

void BatchRun::start_jobs() {
    while (next_ < todo_.size() && running_.size() < static_cast<std::size_t>(o_.jobs)) {
        Job j;
        const auto limits =
            budget_.admit(static_cast<double>(todo_.size() - next_ + running_.size()));
        if (!limits) {
            record_unstarted();
            return;
        }
        j.limit_s = limits->kill_after_s;
        const std::optional<double> share = limits->share_s;
        j.file = todo_[next_++];
        const bool interactive = is_interactive(j.file);
        const fs::path name =
            j.file.filename().empty() ? j.file.parent_path().filename() : j.file.filename();
        const fs::path sub = dir_ / (interactive ? name : j.file.stem());
        fs::create_directories(sub);
        remove_temporaries(sub);
        fs::remove(sub / "result.json");  // a result of an earlier run must not stand for this one
        j.log = sub / (interactive ? "simulate.log" : "plan.log");
        const auto args = child_arguments(j, sub, share);
        try {
            j.pid = spawn_child(args, j.log, j.out_fd);
        } catch (const SpawnError& e) {
            j.start_error = e.what();
            finish(j, 0);
            continue;
        }
        j.started = budget_.now();
        running_.push_back(std::move(j));
    }
}

std::vector<std::string> BatchRun::child_arguments(const Job& j, const fs::path& sub,
                                                   std::optional<double> share) const {
    const bool interactive = is_interactive(j.file);
    std::vector<std::string> args = {
        self_.string(), interactive ? "simulate" : "plan", j.file.string(), "--out", sub.string(),
        "--threads",    std::to_string(o_.threads)};
    if (!o_.config.empty()) {
        args.push_back("--config");
        args.push_back(o_.config);
    }
    if (share && !interactive) {
        args.push_back("--time-limit");
        args.push_back(std::to_string(*share));
    }
    return args;
}

void BatchRun::record_unstarted() {
    for (; next_ < todo_.size(); ++next_) {
        summary_ << csv_field(todo_[next_].string()) << ",,budget,false,,,,,,,,,,0.000,"
                 << csv_field("not started: the time budget of " + o_.budget + " was used up")
                 << "\n";
        ++finished_;
        all_valid_ = false;
    }
    summary_ << std::flush;
    progress();
}

void BatchRun::reap() {
    if (running_.empty())
        return;
    std::vector<pollfd> fds;
    for (const auto& j : running_)
        fds.push_back({j.out_fd, POLLIN, 0});
    ::poll(fds.data(), fds.size(), 200);
    for (std::size_t k = 0; k < running_.size();) {
        Job& j = running_[k];
        drain(j.out_fd, j.output);
        int status = 0;
        if (::waitpid(j.pid, &status, WNOHANG) == 0) {
            const double secs = budget_.now() - j.started;
            if (secs > j.limit_s && !j.timed_out) {
                j.timed_out = true;
                ::kill(-j.pid, SIGKILL);  // the child leads its own process group
            }
            ++k;
            continue;
        }
        drain(j.out_fd, j.output);
        ::close(j.out_fd);
        finish(j, status);
        running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(k));
    }
}

void BatchRun::finish(Job& j, int wait_status) {
    const double secs = j.start_error.empty() ? budget_.now() - j.started : 0.0;
    bool valid = false;
    summary_ << summary_row(j, wait_status, secs, valid) << "\n" << std::flush;
    // The child's whole JSON line (rungs, collision, runs) next to its log, for reports.
    if (const std::string json = last_json_line(j.output); !json.empty() && !j.log.empty())
        write_file_atomically(j.log.parent_path() / "result.json", json + "\n");
    solved_ += valid ? 1 : 0;
    all_valid_ = all_valid_ && valid;
    ++finished_;
    ++finished_here_;
    progress();
}

void BatchRun::progress() const {
    const std::size_t left = total_ - finished_;
    const double eta = finished_here_ ? budget_.elapsed() / static_cast<double>(finished_here_) *
                                            static_cast<double>(left)
                                      : 0.0;
    const int width = 30;
    const int fill =
        total_ ? static_cast<int>(width * std::min(finished_, total_) / total_) : width;
    std::cerr << (tty_ ? "\r" : "") << "[" << std::string(fill, '=')
              << std::string(width - fill, ' ') << "] " << finished_ << "/" << total_ << " solved "
              << solved_ << " ETA " << format_duration(eta) << (tty_ ? "   " : "\n") << std::flush;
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
    auto shard = std::make_shared<std::string>();
    auto dry_run = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand(
        "batch",
        "Plan many scenarios (files, or folders searched recursively for scenario XML; a folder "
        "with a .sumo.cfg and a .cr.xml is an interactive scenario and is co-simulated with "
        "SUMO). Each scenario runs as its own `frenetix plan` (or `frenetix simulate`) process "
        "writing into DIR/<name>/, JOBS at a time, killed after the time limit. DIR/summary.csv "
        "gets one row per scenario as it finishes:\n"
        "  file,benchmark_id,status,valid,TR1,jerk_lon,steering_rate,distance_obstacles,"
        "lane_center,steps,cycle_ms_median,cycle_ms_max,min_clearance_m,seconds,message\n"
        "status is plan's, or timeout, crash, input_error, internal_error (the planner's exit 3). "
        "The process's whole JSON line (ladder rungs, collision) is kept as "
        "DIR/<name>/result.json. Scenarios already in summary.csv are "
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
    cmd->add_option(
        "--shard", *shard,
        "K/N: only part K (1..N) of the scenarios, for running one batch as N jobs "
        "(e.g. a Slurm array) with one --out each. A scenario belongs to part "
        "FNV-1a-64(name) mod N + 1, its name being the file name without .xml (the "
        "benchmark ID) or an interactive folder's name: the parts do not depend on "
        "which other scenarios there are, so adding scenarios moves none of the others");
    cmd->add_flag("--dry-run", *dry_run,
                  "print the scenarios this batch (or shard) would plan, one path per line, and "
                  "plan none");
    cmd->callback([&action, paths, out, jobs, timeout, config, threads, budget, shard, dry_run] {
        action = [paths, out, jobs, timeout, config, threads, budget, shard, dry_run] {
            BatchRun run(
                {*paths, *out, *jobs, *timeout, *config, *threads, *budget, *shard, *dry_run});
            return run.run();
        };
    });
}

}  // namespace frenetix::cli
