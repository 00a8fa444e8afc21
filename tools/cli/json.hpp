#pragma once

#include <string>
#include <string_view>

namespace frenetix::cli {

/// A JSON string literal (with quotes) for `text`, escaping per RFC 8259.
[[nodiscard]] std::string json_string(std::string_view text);

/// A JSON number for a finite double in its shortest round-trip form; "null" otherwise (JSON has
/// no NaN or infinity).
[[nodiscard]] std::string json_number(double v);

}  // namespace frenetix::cli
