#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include <frenetix/common/config.hpp>

namespace frenetix {

struct ConfigNode::Impl {
    YAML::Node node;
    std::string origin;  // file name
    std::string path;    // key path of this mapping ("" at the top)
    std::set<std::string> read;

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw ConfigError(origin + ": " + (path.empty() ? key : path + "." + key) + ": " + what);
    }

    YAML::Node get(const std::string& key) {
        const YAML::Node v = node[key];
        if (!v.IsDefined() || v.IsNull()) {
            fail(key, "missing required key");
        }
        read.insert(key);
        return v;
    }

    template <class T>
    T scalar(const std::string& key, const char* what) {
        const YAML::Node v = get(key);
        if (!v.IsScalar())
            fail(key, std::string("expected ") + what);
        try {
            return v.as<T>();
        } catch (const YAML::Exception&) {
            fail(key, std::string("expected ") + what + ", found '" + v.Scalar() + "'");
        }
    }
};

ConfigNode::ConfigNode(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ConfigNode::ConfigNode(ConfigNode&&) noexcept = default;
ConfigNode& ConfigNode::operator=(ConfigNode&&) noexcept = default;
ConfigNode::~ConfigNode() = default;

namespace {
std::unique_ptr<ConfigNode::Impl> make(YAML::Node n, std::string origin, std::string path) {
    if (!n.IsMap()) {
        throw ConfigError(origin + (path.empty() ? "" : ": " + path) +
                          ": expected a mapping of keys");
    }
    return std::make_unique<ConfigNode::Impl>(
        ConfigNode::Impl{std::move(n), std::move(origin), std::move(path), {}});
}
}  // namespace

ConfigNode ConfigNode::load_file(const std::filesystem::path& file) {
    try {
        return ConfigNode(make(YAML::LoadFile(file.string()), file.string(), ""));
    } catch (const YAML::Exception& e) {
        throw ConfigError(file.string() + ": " + e.what());
    }
}

ConfigNode ConfigNode::load_text(const std::string& text, const std::string& origin) {
    try {
        return ConfigNode(make(YAML::Load(text), origin, ""));
    } catch (const YAML::Exception& e) {
        throw ConfigError(origin + ": " + e.what());
    }
}

double ConfigNode::real(const std::string& key) {
    const double v = impl_->scalar<double>(key, "a number");
    if (!std::isfinite(v))
        impl_->fail(key, "must be finite");
    return v;
}

double ConfigNode::real_in(const std::string& key, double lo, double hi) {
    const double v = real(key);
    if (v < lo || v > hi) {
        impl_->fail(key, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                             "], found " + std::to_string(v));
    }
    return v;
}

int ConfigNode::integer(const std::string& key) {
    return impl_->scalar<int>(key, "an integer");
}
bool ConfigNode::boolean(const std::string& key) {
    return impl_->scalar<bool>(key, "true or false");
}
std::string ConfigNode::text(const std::string& key) {
    return impl_->scalar<std::string>(key, "a string");
}

std::vector<std::string> ConfigNode::texts(const std::string& key) {
    const YAML::Node v = impl_->get(key);
    if (!v.IsSequence())
        impl_->fail(key, "expected a list");
    std::vector<std::string> out;
    for (const auto& item : v) {
        if (!item.IsScalar())
            impl_->fail(key, "expected a list of strings");
        out.push_back(item.Scalar());
    }
    return out;
}

std::vector<double> ConfigNode::reals(const std::string& key) {
    const YAML::Node v = impl_->get(key);
    if (!v.IsSequence())
        impl_->fail(key, "expected a list");
    std::vector<double> out;
    for (const auto& item : v) {
        double x = 0.0;
        if (!item.IsScalar() || !YAML::convert<double>::decode(item, x) || !std::isfinite(x))
            impl_->fail(key, "expected a list of finite numbers");
        out.push_back(x);
    }
    return out;
}

ConfigNode ConfigNode::child(const std::string& key) {
    YAML::Node v = impl_->get(key);
    const std::string path = impl_->path.empty() ? key : impl_->path + "." + key;
    return ConfigNode(make(v, impl_->origin, path));
}

void ConfigNode::fail(const std::string& key, const std::string& what) const {
    impl_->fail(key, what);
}

bool ConfigNode::has(const std::string& key) const {
    const YAML::Node v = impl_->node[key];
    return v.IsDefined() && !v.IsNull();
}

void ConfigNode::finish() const {
    std::string unknown;
    for (const auto& kv : impl_->node) {
        // A key that is no scalar (a sequence or map as a key: YAML allows it) cannot be one of
        // ours; as<std::string>() would throw yaml-cpp's own exception instead of ConfigError.
        const std::string k =
            kv.first.IsScalar() ? kv.first.as<std::string>() : "<a non-scalar key>";
        if (!impl_->read.count(k))
            unknown += (unknown.empty() ? "" : ", ") + k;
    }
    if (!unknown.empty()) {
        throw ConfigError(impl_->origin + ": " + (impl_->path.empty() ? "" : impl_->path + ": ") +
                          "unknown key(s): " + unknown);
    }
}

}  // namespace frenetix
