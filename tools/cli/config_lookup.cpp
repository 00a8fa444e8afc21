#include "config_lookup.hpp"

#include <frenetix/common/config_dir.hpp>

namespace frenetix::cli {

std::string config_help(const std::string& what, const std::string& name) {
    return what + " (default: " + name +
           " in the config folder: $FRENETIX_CONFIG_DIR, else <exe>/../share/frenetix/configs, "
           "else the source tree's configs/)";
}

std::filesystem::path config_file(const std::string& given, const std::string& name) {
    if (!given.empty())
        return given;
    return find_config_dir(FRENETIX_SOURCE_CONFIG_DIR) / name;
}

}  // namespace frenetix::cli
