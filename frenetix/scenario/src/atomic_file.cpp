#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <frenetix/scenario/atomic_file.hpp>

namespace frenetix {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
    namespace fs = std::filesystem;
    // Beside the target, so the rename stays within one file system; the PID keeps concurrent
    // writers (a batch running in parallel) off each other's temporaries.
    fs::path tmp = path;
    tmp += ".tmp";
    tmp += std::to_string(getpid());
    auto fail = [&](const std::string& what) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw std::runtime_error("cannot write " + path.string() + ": " + what);
    };
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) {
        fail(std::strerror(errno));
    }
    const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
    const bool flushed = std::fflush(f) == 0 && fsync(fileno(f)) == 0;
    const bool closed = std::fclose(f) == 0;
    if (!written || !flushed || !closed) {
        fail("write failed");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fail(ec.message());
    }
}

}  // namespace frenetix
