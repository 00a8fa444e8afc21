#pragma once

#include <stdexcept>
#include <string>

namespace frenetix {

/// Every problem with scenario or solution input: names the file, the line (0 when unknown, e.g.
/// for models built in code), the element path and what was expected. Readers throw it before
/// returning anything, so no caller ever sees a half-filled model.
class ScenarioError : public std::runtime_error {
  public:
    ScenarioError(std::string file, int line, std::string element, std::string message);

    [[nodiscard]] const std::string& file() const { return file_; }
    [[nodiscard]] int line() const { return line_; }
    [[nodiscard]] const std::string& element() const { return element_; }
    [[nodiscard]] const std::string& message() const { return message_; }

  private:
    std::string file_;
    int line_;
    std::string element_;
    std::string message_;
};

}  // namespace frenetix
