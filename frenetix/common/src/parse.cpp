#include <charconv>
#include <cmath>

#include <frenetix/common/parse.hpp>

namespace frenetix {

std::string_view trim(std::string_view t) {
    const auto first = t.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) {
        return {};
    }
    const auto last = t.find_last_not_of(" \t\r\n");
    return t.substr(first, last - first + 1);
}

std::optional<double> parse_real(std::string_view t) {
    t = trim(t);
    if (!t.empty() && t.front() == '+') {
        t.remove_prefix(1);
    }
    if (t.empty()) {
        return std::nullopt;
    }
    double v = 0.0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    // from_chars accepts "nan" and "inf"; a scenario never may.
    if (ec != std::errc{} || p != t.data() + t.size() || !std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

std::optional<int> parse_int(std::string_view t) {
    t = trim(t);
    if (!t.empty() && t.front() == '+') {
        t.remove_prefix(1);
    }
    int v = 0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc{} || p != t.data() + t.size() || t.empty()) {
        return std::nullopt;
    }
    return v;
}

}  // namespace frenetix
