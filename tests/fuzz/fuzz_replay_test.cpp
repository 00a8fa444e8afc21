// Every input the fuzzers found a bug with is kept under tests/data/fuzz/<target>/ and replayed
// here in the normal test run: the body must return without an escaping exception (under the
// asan preset, without a sanitizer report either).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_bodies.hpp"

namespace frenetix::fuzz {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, EveryKeptInputIsHandled) {
    const fs::path root = FRENETIX_FUZZ_REGRESSIONS;
    ASSERT_TRUE(fs::is_directory(root)) << root;
    std::size_t replayed = 0;
    for (const Target& t : targets()) {
        const fs::path dir = root / std::string(t.name);
        if (!fs::is_directory(dir))
            continue;
        for (const auto& e : fs::directory_iterator(dir)) {
            std::ifstream in(e.path(), std::ios::binary);
            const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
            EXPECT_NO_THROW(
                t.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()))
                << e.path();
            ++replayed;
        }
    }
    // Every folder names a target (a misnamed one would silently replay nothing).
    for (const auto& e : fs::directory_iterator(root)) {
        if (!e.is_directory())
            continue;
        bool known = false;
        for (const Target& t : targets())
            known = known || e.path().filename() == std::string(t.name);
        EXPECT_TRUE(known) << e.path();
    }
    EXPECT_GT(replayed, 0u);
}

TEST(FuzzRegressions, BodiesAnswerEmptyAndGarbageInputWithoutEscapingExceptions) {
    const std::string garbage[] = {"",     "<",        "<?xml version=\"1.0\"?><commonRoad",
                                   "{[: ", "a: [1, 2", std::string(64, '\xff')};
    for (const Target& t : targets()) {
        for (const auto& g : garbage) {
            EXPECT_NO_THROW(t.run(reinterpret_cast<const std::uint8_t*>(g.data()), g.size()))
                << t.name;
        }
    }
}

}  // namespace
}  // namespace frenetix::fuzz
