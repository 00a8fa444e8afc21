#include <cstdlib>
#include <system_error>

#include <frenetix/common/config.hpp>
#include <frenetix/common/config_dir.hpp>

namespace frenetix {

std::optional<std::filesystem::path> executable_path() {
    std::error_code ec;
    auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec)
        return std::nullopt;
    return p;
}

std::vector<std::filesystem::path> config_dir_candidates(const std::filesystem::path& build_tree) {
    std::vector<std::filesystem::path> out;
    if (const char* env = std::getenv("FRENETIX_CONFIG_DIR"); env != nullptr && *env != '\0')
        out.emplace_back(env);
    if (const auto exe = executable_path())
        out.push_back(exe->parent_path().parent_path() / "share" / "frenetix" / "configs");
    if (!build_tree.empty())
        out.push_back(build_tree);
    return out;
}

std::filesystem::path find_config_dir(const std::filesystem::path& build_tree) {
    std::string tried;
    for (const auto& dir : config_dir_candidates(build_tree)) {
        std::error_code ec;
        if (std::filesystem::is_regular_file(dir / "planner.yaml", ec))
            return dir;
        tried += "\n  " + dir.string();
    }
    throw ConfigError(
        "no configuration folder found (one holding planner.yaml); give --config FILE or set "
        "FRENETIX_CONFIG_DIR. Tried:" +
        (tried.empty() ? std::string("\n  (nowhere)") : tried));
}

}  // namespace frenetix
