#include <frenetix/curvilinear/settings.hpp>

namespace frenetix::curvilinear {

FrameConfig frame_config_from(ConfigNode node) {
    FrameConfig c;
    c.lateral_limit = node.real_in("lateral_limit_m", 0.1, 1000.0);
    c.min_q = node.real_in("min_q", 0.001, 0.99);
    node.finish();
    return c;
}

RouteSettings load_route_settings(const std::filesystem::path& file) {
    return route_settings_from(ConfigNode::load_file(file));
}

RouteSettings route_settings_from(ConfigNode root) {
    RouteSettings s;
    s.route = RouteConfig::from_config(root.child("route"));
    s.reference_path = ReferencePathConfig::from_config(root.child("reference_path"));
    s.frame = frame_config_from(root.child("frame"));
    root.finish();
    return s;
}

}  // namespace frenetix::curvilinear
