#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace frenetix {

/// The places a program looks for its configuration folder (the one holding planner.yaml,
/// route.yaml, checker.yaml and vehicles/) when it is given no --config, in order:
/// $FRENETIX_CONFIG_DIR; <folder of the running executable>/../share/frenetix/configs (the
/// install tree, wherever the prefix was copied to); `build_tree`, the source tree's configs/ a
/// build-tree binary was compiled against (empty for none).
[[nodiscard]] std::vector<std::filesystem::path> config_dir_candidates(
    const std::filesystem::path& build_tree);

/// The first candidate holding planner.yaml. Throws ConfigError naming every place tried.
[[nodiscard]] std::filesystem::path find_config_dir(const std::filesystem::path& build_tree);

/// The running executable's path (/proc/self/exe); nullopt where it cannot be read.
[[nodiscard]] std::optional<std::filesystem::path> executable_path();

}  // namespace frenetix
