#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace frenetix::cli {

/// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     ///< ran, but the answer is "no" (e.g. no route)
inline constexpr int kExitInputError = 2;  ///< bad input or usage
/// An internal error: a failed invariant, memory exhausted, a failed fork or pipe, an
/// unsupported combination (frenetix::InternalError and the standard library's equivalents).
inline constexpr int kExitInternalError = 3;

/// Each subcommand registers itself on the app and stores the action to run when it is chosen.
using Action = std::function<int()>;
void add_info_command(CLI::App& app, Action& action);
void add_default_scenario_command(CLI::App& app, Action& action);
void add_route_command(CLI::App& app, Action& action);
void add_reach_command(CLI::App& app, Action& action);
void add_check_command(CLI::App& app, Action& action);
void add_render_command(CLI::App& app, Action& action);
void add_plan_command(CLI::App& app, Action& action);
void add_batch_command(CLI::App& app, Action& action);
void add_summary_command(CLI::App& app, Action& action);
void add_simulate_command(CLI::App& app, Action& action);
void add_make_interactive_command(CLI::App& app, Action& action);

}  // namespace frenetix::cli
