#pragma once

#include <filesystem>
#include <string_view>

namespace frenetix {

/// Writes `content` to `path` so that readers see either the old file or the complete new one:
/// a temporary file beside the target, flushed, then renamed over it. Throws std::runtime_error
/// naming the path when any step fails (the temporary file is removed).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace frenetix
