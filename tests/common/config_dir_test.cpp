// The run-time config lookup: $FRENETIX_CONFIG_DIR, <exe>/../share/frenetix/configs, the
// build tree; the error names every place tried.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <frenetix/common/config.hpp>
#include <frenetix/common/config_dir.hpp>

namespace frenetix {
namespace {

namespace fs = std::filesystem;

struct ScratchDir {
    fs::path path;
    explicit ScratchDir(const std::string& name)
        : path(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~ScratchDir() { fs::remove_all(path); }
};

struct EnvGuard {
    EnvGuard() { ::unsetenv("FRENETIX_CONFIG_DIR"); }
    ~EnvGuard() { ::unsetenv("FRENETIX_CONFIG_DIR"); }
};

TEST(ConfigDir, EnvironmentFirstThenInstallTreeThenBuildTree) {
    const EnvGuard guard;
    ScratchDir env("frenetix_env_cfg"), build("frenetix_build_cfg");
    std::ofstream(env.path / "planner.yaml") << "x: 1\n";
    std::ofstream(build.path / "planner.yaml") << "x: 1\n";
    // Without the variable: the install tree beside the test binary (absent), then the build tree.
    const auto c = config_dir_candidates(build.path);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0], executable_path()->parent_path().parent_path() / "share/frenetix/configs");
    EXPECT_EQ(c[1], build.path);
    EXPECT_EQ(find_config_dir(build.path), build.path);
    ::setenv("FRENETIX_CONFIG_DIR", env.path.c_str(), 1);
    EXPECT_EQ(config_dir_candidates(build.path).front(), env.path);
    EXPECT_EQ(find_config_dir(build.path), env.path);
}

TEST(ConfigDir, NoneFoundNamesEveryPlaceTried) {
    const EnvGuard guard;
    ScratchDir empty("frenetix_empty_cfg");
    ::setenv("FRENETIX_CONFIG_DIR", (empty.path / "nothing").c_str(), 1);
    try {
        (void)find_config_dir(empty.path);
        FAIL() << "no planner.yaml anywhere, yet a folder was found";
    } catch (const ConfigError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find((empty.path / "nothing").string()), std::string::npos) << m;
        EXPECT_NE(m.find("share/frenetix/configs"), std::string::npos) << m;
        EXPECT_NE(m.find("\n  " + empty.path.string()), std::string::npos) << m;
        EXPECT_NE(m.find("--config"), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace frenetix
