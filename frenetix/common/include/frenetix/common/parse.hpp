#pragma once

#include <optional>
#include <string_view>

namespace frenetix {

/// Strict number parsing for files the project reads (scenarios, solutions, manifests): the
/// whole text (surrounding blanks ignored, an optional '+') must be the number.

/// A finite double in decimal or exponent form; nullopt otherwise (NaN and infinities too).
[[nodiscard]] std::optional<double> parse_real(std::string_view text);
/// An int; nullopt otherwise.
[[nodiscard]] std::optional<int> parse_int(std::string_view text);
/// The text without leading and trailing blanks (space, tab, CR, LF).
[[nodiscard]] std::string_view trim(std::string_view text);

}  // namespace frenetix
