#include <frenetix/scenario/scenario_error.hpp>

namespace frenetix {
namespace {

std::string compose(const std::string& file, int line, const std::string& element,
                    const std::string& message) {
    std::string text = file;
    if (line > 0) {
        text += ":" + std::to_string(line);
    }
    text += ": ";
    if (!element.empty()) {
        text += "<" + element + ">: ";
    }
    return text + message;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, int line, std::string element, std::string message)
    : std::runtime_error(compose(file, line, element, message)),
      file_(std::move(file)),
      line_(line),
      element_(std::move(element)),
      message_(std::move(message)) {}

}  // namespace frenetix
