// The `frenetix` command line: one subcommand per task, JSON on stdout, errors on stderr.
#include <exception>
#include <iostream>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <frenetix/common/config.hpp>
#include <frenetix/scenario/scenario_error.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
    using namespace frenetix::cli;
    CLI::App app{
        "frenetix: a sampling-based Frenet motion planner for CommonRoad scenarios.\n"
        "Exit codes: 0 success, 1 the task ran but failed (e.g. no route), 2 bad input or usage."};
    app.require_subcommand(1);
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose, "log debug messages to stderr");
    Action action;
    add_info_command(app, action);
    add_default_scenario_command(app, action);
    add_route_command(app, action);
    add_check_command(app, action);
    add_render_command(app, action);
    add_plan_command(app, action);
    add_batch_command(app, action);
    add_simulate_command(app, action);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? kExitOk : kExitInputError;
    }
    spdlog::set_default_logger(spdlog::stderr_color_mt("frenetix"));
    spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::warn);
    try {
        return action ? action() : kExitInputError;
    } catch (const frenetix::ScenarioError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitInputError;
    } catch (const frenetix::ConfigError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitInputError;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return kExitInputError;
    }
}
