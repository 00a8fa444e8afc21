// The `frenetix` command line: one subcommand per task, JSON on stdout, errors on stderr.
#include <csignal>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <system_error>

#include <malloc.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <frenetix/common/config.hpp>
#include <frenetix/scenario/scenario_error.hpp>

#include "batch_util.hpp"
#include "commands.hpp"

namespace {

/// A child of `frenetix batch` (FRENETIX_DIE_WITH_PARENT holds the batch's PID) must not outlive
/// it: the kernel kills it when the batch dies, however the batch dies. Returns false when the
/// batch is already gone (it died between starting this process and this call).
bool die_with_parent() {
    const char* parent = std::getenv(frenetix::cli::kDieWithParentVariable);
    if (parent == nullptr)
        return true;
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    return std::to_string(::getppid()) == parent;
}

/// A scenario is planned several times (approach factors, retries), and each run's evaluators
/// allocate and free tens of MB of candidate buffers (3 MB per channel at the densest level). By
/// default glibc maps such blocks afresh and returns them at free, so every run faults the same
/// pages in again; kept in the heap (no mmap below 32 MB, no trimming), later runs reuse them.
void keep_freed_buffers() {
    ::mallopt(M_MMAP_THRESHOLD, 32 << 20);
    ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace frenetix::cli;
    if (!die_with_parent())
        return kExitInternalError;
    keep_freed_buffers();
    CLI::App app{
        "frenetix: a sampling-based Frenet motion planner for CommonRoad scenarios.\n"
        "Exit codes: 0 success, 1 the task ran but failed (e.g. no route), 2 bad input or usage, "
        "3 internal error (a bug or a resource limit, e.g. out of memory)."};
    app.require_subcommand(1);
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose, "log debug messages to stderr");
    Action action;
    add_info_command(app, action);
    add_default_scenario_command(app, action);
    add_route_command(app, action);
    add_reach_command(app, action);
    add_check_command(app, action);
    add_render_command(app, action);
    add_plan_command(app, action);
    add_batch_command(app, action);
    add_summary_command(app, action);
    add_simulate_command(app, action);
    add_make_interactive_command(app, action);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kExitOk : kExitInputError;
    }
    spdlog::set_default_logger(spdlog::stderr_color_mt("frenetix"));
    spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::warn);
    // Bad input and usage (exit 2) are told apart from internal errors (exit 3): the input
    // errors are the readers' and loaders' exceptions, std::invalid_argument, files that cannot
    // be read or written, and the runtime errors the tools raise for their environment (no SUMO,
    // a manifest that does not parse); everything else is frenetix's fault or the machine's.
    auto input_error = [](const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitInputError;
    };
    auto internal_error = [](const std::string& what) {
        std::cerr << "internal error: " << what
                  << " (a bug or a resource limit of frenetix, not bad input)\n";
        return kExitInternalError;
    };
    try {
        return action ? action() : kExitInputError;
    } catch (const frenetix::ScenarioError& e) {
        return input_error(e);
    } catch (const frenetix::ConfigError& e) {
        return input_error(e);
    } catch (const std::invalid_argument& e) {
        return input_error(e);
    } catch (const std::filesystem::filesystem_error& e) {
        return input_error(e);
    } catch (const std::bad_alloc&) {
        return internal_error("out of memory");
    } catch (const std::system_error& e) {
        return internal_error(e.what());
    } catch (const std::logic_error& e) {
        return internal_error(e.what());  // InternalError, out_of_range, ...
    } catch (const std::runtime_error& e) {
        return input_error(e);
    } catch (const std::exception& e) {
        return internal_error(e.what());
    } catch (...) {
        return internal_error("an exception of unknown type");
    }
}
