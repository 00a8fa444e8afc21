#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <frenetix/common/clock.hpp>

namespace frenetix {

double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

std::time_t file_timestamp() {
    const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
    if (epoch == nullptr)
        return std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    const std::string text(epoch);
    std::size_t used = 0;
    long long seconds = -1;
    try {
        seconds = std::stoll(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (text.empty() || used != text.size() || seconds < 0 || text.front() == '+' ||
        text.front() == ' ')
        throw std::invalid_argument("SOURCE_DATE_EPOCH: '" + text +
                                    "' is not a whole number of seconds since 1970");
    return static_cast<std::time_t>(seconds);
}

}  // namespace frenetix
