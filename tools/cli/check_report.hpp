#pragma once

#include <filesystem>
#include <string>

#include <frenetix/checks/road.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/planner/judge.hpp>

namespace frenetix::cli {

/// What `check` judges with: checker.yaml's tr1 and road sections and the vehicles/ beside it.
struct CheckerConfig {
    costs::Tr1Weights weights;
    checks::RoadConfig road;
    std::filesystem::path vehicles;
};

/// Loads checker.yaml (every key required, none unknown). Throws ConfigError naming file and key.
[[nodiscard]] CheckerConfig load_checker_config(const std::filesystem::path& file);

/// `frenetix check`'s JSON object: {"valid", "reasons", "checks": {...}, "cost": {...}}. The
/// Python module parses the same text, so both report alike.
[[nodiscard]] std::string check_json(const planner::Judgement& j);

}  // namespace frenetix::cli
