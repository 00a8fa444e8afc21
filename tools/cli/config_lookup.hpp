#pragma once

#include <filesystem>
#include <string>

namespace frenetix::cli {

/// The help text of a --config option whose default is `name` in the config folder.
[[nodiscard]] std::string config_help(const std::string& what, const std::string& name);

/// The --config file: as given, else `name` in the config folder found at run time
/// ($FRENETIX_CONFIG_DIR, <exe>/../share/frenetix/configs, then this build's source tree).
/// Throws ConfigError naming every place tried.
[[nodiscard]] std::filesystem::path config_file(const std::string& given, const std::string& name);

}  // namespace frenetix::cli
