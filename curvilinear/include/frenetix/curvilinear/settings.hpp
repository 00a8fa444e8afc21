#pragma once

#include <filesystem>

#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/curvilinear/reference_path.hpp>
#include <frenetix/curvilinear/route.hpp>

namespace frenetix::curvilinear {

/// The `route`, `reference_path` and `frame` sections of a configuration file.
struct RouteSettings {
    RouteConfig route;
    ReferencePathConfig reference_path;
    FrameConfig frame;
    friend bool operator==(const RouteSettings&, const RouteSettings&) = default;
};

[[nodiscard]] FrameConfig frame_config_from(ConfigNode node);

/// Loads the three sections from a YAML file; throws ConfigError naming the file and key on a
/// missing or unknown key.
[[nodiscard]] RouteSettings load_route_settings(const std::filesystem::path& file);
/// The same from a parsed document (e.g. ConfigNode::load_text).
[[nodiscard]] RouteSettings route_settings_from(ConfigNode root);

}  // namespace frenetix::curvilinear
