#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace frenetix {

/// A configuration problem: names the file and the key path (e.g. "reference_path.spacing_m").
class ConfigError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Strict read access to one YAML mapping. Every getter requires the key (no silent defaults);
/// `finish()` fails on any key that was never read, so a typo is caught at load time. yaml-cpp
/// stays inside config.cpp: it is slow to compile and must not leak into widely included headers.
class ConfigNode {
  public:
    /// Parses a YAML file whose top level is a mapping.
    [[nodiscard]] static ConfigNode load_file(const std::filesystem::path& file);
    /// Parses YAML text; `origin` names it in errors.
    [[nodiscard]] static ConfigNode load_text(const std::string& text, const std::string& origin);

    [[nodiscard]] double real(const std::string& key);
    /// A real in [lo, hi]; fails naming the key otherwise.
    [[nodiscard]] double real_in(const std::string& key, double lo, double hi);
    [[nodiscard]] int integer(const std::string& key);
    [[nodiscard]] bool boolean(const std::string& key);
    [[nodiscard]] std::string text(const std::string& key);
    [[nodiscard]] std::vector<std::string> texts(const std::string& key);
    [[nodiscard]] std::vector<double> reals(const std::string& key);
    [[nodiscard]] ConfigNode child(const std::string& key);
    [[nodiscard]] bool has(const std::string& key) const;

    /// Throws ConfigError naming every key of this mapping that no getter asked for.
    void finish() const;

    /// Throws ConfigError naming the file and the key's path, for checks across keys or values
    /// the getters cannot express ("<file>: <path>.<key>: <what>").
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;

    ConfigNode(ConfigNode&&) noexcept;
    ConfigNode& operator=(ConfigNode&&) noexcept;
    ~ConfigNode();

    struct Impl;  // opaque; public only so config.cpp's helpers can name it

  private:
    explicit ConfigNode(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace frenetix
