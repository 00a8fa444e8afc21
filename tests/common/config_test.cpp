#include <gtest/gtest.h>

#include <frenetix/common/config.hpp>

namespace frenetix {
namespace {

TEST(Config, TypedStrictAccess) {
    ConfigNode root = ConfigNode::load_text(
        "a: 1.5\nb: 3\nflag: true\nname: x\nlist: [p, q]\nsub:\n  c: 2.0\n", "test.yaml");
    EXPECT_DOUBLE_EQ(root.real("a"), 1.5);
    EXPECT_EQ(root.integer("b"), 3);
    EXPECT_TRUE(root.boolean("flag"));
    EXPECT_EQ(root.text("name"), "x");
    EXPECT_EQ(root.texts("list"), (std::vector<std::string>{"p", "q"}));
    ConfigNode sub = root.child("sub");
    EXPECT_DOUBLE_EQ(sub.real_in("c", 0.0, 5.0), 2.0);
    EXPECT_NO_THROW(sub.finish());
    EXPECT_NO_THROW(root.finish());
}

TEST(Config, MissingUnknownAndMistypedKeysFailNamingThem) {
    auto expect_message = [](auto&& f, const std::string& text) {
        try {
            f();
            FAIL() << "no error, expected: " << text;
        } catch (const ConfigError& e) {
            EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        }
    };
    expect_message(
        [] {
            ConfigNode n = ConfigNode::load_text("sub:\n  c: 1\n", "f.yaml");
            (void)n.child("sub").real("d");
        },
        "f.yaml: sub.d: missing required key");
    expect_message(
        [] {
            ConfigNode n = ConfigNode::load_text("a: 1\ntypo: 2\n", "f.yaml");
            (void)n.real("a");
            n.finish();
        },
        "unknown key(s): typo");
    // YAML allows a sequence as a key; it is none of ours (and used to escape as yaml-cpp's
    // exception: the fuzzer's input tests/data/fuzz/route_config/non_scalar_key.yaml).
    expect_message(
        [] {
            ConfigNode n = ConfigNode::load_text("a: 1\n? [x, y]\n: 2\n", "f.yaml");
            (void)n.real("a");
            n.finish();
        },
        "f.yaml: unknown key(s): <a non-scalar key>");
    expect_message(
        [] {
            ConfigNode n = ConfigNode::load_text("a: fast\n", "f.yaml");
            (void)n.real("a");
        },
        "a: expected a number, found 'fast'");
    expect_message(
        [] {
            ConfigNode n = ConfigNode::load_text("a: .nan\n", "f.yaml");
            (void)n.real("a");
        },
        "a: must be finite");
    expect_message(
        [] {
            ConfigNode n = ConfigNode::load_text("a: 7\n", "f.yaml");
            (void)n.real_in("a", 0.0, 5.0);
        },
        "must lie in");
    expect_message([] { (void)ConfigNode::load_text("a: [1, 2\n", "broken.yaml"); }, "broken.yaml");
    expect_message([] { (void)ConfigNode::load_file("/nonexistent/x.yaml"); },
                   "/nonexistent/x.yaml");
    expect_message([] { (void)ConfigNode::load_text("- 1\n- 2\n", "list.yaml"); },
                   "expected a mapping");
}

}  // namespace
}  // namespace frenetix

namespace frenetix {
namespace {

TEST(Config, ListsOfNumbers) {
    ConfigNode n =
        ConfigNode::load_text("a: [0.5, 1, -2e-1]\nb: [1, x]\nc: 3\nd: [.nan]\n", "l.yaml");
    const auto a = n.reals("a");
    ASSERT_EQ(a.size(), 3u);
    EXPECT_DOUBLE_EQ(a[0], 0.5);
    EXPECT_DOUBLE_EQ(a[1], 1.0);
    EXPECT_DOUBLE_EQ(a[2], -0.2);
    EXPECT_THROW((void)n.reals("b"), ConfigError);  // not a number
    EXPECT_THROW((void)n.reals("c"), ConfigError);  // not a list
    EXPECT_THROW((void)n.reals("d"), ConfigError);  // not finite
}

}  // namespace
}  // namespace frenetix
