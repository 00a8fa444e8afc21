#pragma once
// Helpers shared by the scenario and solution readers: strict typed access to tinyxml2 elements
// that throws ScenarioError with file, line and element path.

#include <optional>
#include <string>
#include <string_view>

#include <tinyxml2.h>

#include <frenetix/common/parse.hpp>
#include <frenetix/common/vec2.hpp>
#include <frenetix/scenario/scenario_error.hpp>

namespace frenetix::scenario::detail {

class XmlContext {
  public:
    explicit XmlContext(std::string file) : file_(std::move(file)) {}

    [[nodiscard]] const std::string& file() const { return file_; }

    /// Element path such as "commonRoad/lanelet[id=3]/leftBound/point", for error messages.
    [[nodiscard]] static std::string path_of(const tinyxml2::XMLElement* e);

    [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& message) const;

    /// Loads and parses a file or text; throws ScenarioError with the parser's line on failure.
    void load_file(tinyxml2::XMLDocument& doc) const;
    void load_text(tinyxml2::XMLDocument& doc, std::string_view text) const;

    [[nodiscard]] const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* e,
                                                    const char* name) const;
    [[nodiscard]] static const tinyxml2::XMLElement* opt_child(const tinyxml2::XMLElement* e,
                                                               const char* name) {
        return e->FirstChildElement(name);
    }

    [[nodiscard]] std::string text(const tinyxml2::XMLElement* e) const;
    [[nodiscard]] double real(const tinyxml2::XMLElement* e) const;
    [[nodiscard]] int integer(const tinyxml2::XMLElement* e) const;
    [[nodiscard]] bool boolean(const tinyxml2::XMLElement* e) const;

    [[nodiscard]] std::string attribute(const tinyxml2::XMLElement* e, const char* name) const;
    [[nodiscard]] static std::optional<std::string> opt_attribute(const tinyxml2::XMLElement* e,
                                                                  const char* name);
    [[nodiscard]] double real_attribute(const tinyxml2::XMLElement* e, const char* name) const;
    [[nodiscard]] int int_attribute(const tinyxml2::XMLElement* e, const char* name) const;

    [[nodiscard]] double real_child(const tinyxml2::XMLElement* e, const char* name) const {
        return real(child(e, name));
    }
    [[nodiscard]] int int_child(const tinyxml2::XMLElement* e, const char* name) const {
        return integer(child(e, name));
    }
    [[nodiscard]] Vec2 point(const tinyxml2::XMLElement* e) const;

  private:
    std::string file_;
};

using frenetix::parse_int;
using frenetix::parse_real;
using frenetix::trim;

}  // namespace frenetix::scenario::detail
