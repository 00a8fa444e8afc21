// Solutions, scenarios, pictures and summaries are written so that a reader never sees a
// partial file, even when the writer is killed in the middle.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <frenetix/scenario/atomic_file.hpp>

#include "../support/test_support.hpp"

namespace frenetix {
namespace {

namespace fs = std::filesystem;

/// Whether a temporary of `target` ("<target>.tmp<pid>") exists with some bytes in it.
bool temporary_growing(const fs::path& target) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(target.parent_path(), ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(target.filename().string() + ".tmp", 0) == 0 && e.file_size(ec) > 0)
            return true;
    }
    return false;
}

TEST(AtomicFile, AWriterKilledMidWriteLeavesTheOldFileWhole) {
    test::TempDir dir;
    const fs::path target = dir.path() / "solution.xml";
    write_file_atomically(target, "old and whole");
    // Large enough that writing and syncing it takes far longer than noticing it has begun.
    const std::string big(128u << 20, 'x');
    const pid_t writer = ::fork();
    ASSERT_GE(writer, 0);
    if (writer == 0) {
        write_file_atomically(target, big);
        ::_exit(0);
    }
    bool seen = false;
    for (int k = 0; k < 2000 && !seen; ++k) {
        seen = temporary_growing(target);
        if (!seen)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ::kill(writer, SIGKILL);
    int status = 0;
    ::waitpid(writer, &status, 0);
    EXPECT_TRUE(seen) << "the writer was not caught writing";
    // Old or new, never a mix or a prefix.
    const std::string now = test::read_text(target);
    EXPECT_TRUE(now == "old and whole" || now.size() == big.size()) << now.size();
    EXPECT_TRUE(WIFSIGNALED(status) || now.size() == big.size());
}

TEST(AtomicFile, AFailedWriteNamesThePathAndLeavesNoTemporary) {
    test::TempDir dir;
    const fs::path target = dir.path() / "missing" / "solution.xml";  // no such folder
    try {
        write_file_atomically(target, "content");
        ADD_FAILURE() << "wrote into a missing folder";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(target));
}

}  // namespace
}  // namespace frenetix
