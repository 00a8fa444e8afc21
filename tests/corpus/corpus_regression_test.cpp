// Plans the whole non-interactive corpus with `frenetix batch` (as a user would) and fails when
// fewer scenarios come out valid than the shipped figure in tests/data/corpus_figures.tsv, which
// the README quotes. Raise the figure when the planner solves more.
#include <algorithm>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <frenetix/corpus/manifest.hpp>

#include "../support/test_support.hpp"

namespace frenetix {
namespace {

int shipped_figure(const std::string& key) {
    std::ifstream in(FRENETIX_TEST_DATA_DIR "/corpus_figures.tsv");
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::string k;
        int v = 0;
        if (line.empty() || line[0] == '#' || !(row >> k >> v))
            continue;
        if (k == key)
            return v;
    }
    throw std::runtime_error("tests/data/corpus_figures.tsv has no " + key);
}

/// Splits one CSV line (fields may be quoted, with "" for a quote).
std::vector<std::string> csv_fields(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
            out.back() += '"';
            ++i;
        } else if (c == '"') {
            quoted = !quoted;
        } else if (c == ',' && !quoted) {
            out.emplace_back();
        } else {
            out.back() += c;
        }
    }
    return out;
}

TEST(CorpusRegression, ValidCountDoesNotDropBelowTheShippedFigure) {
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    std::size_t expected_rows = 0;
    for (const auto& row : corpus::read_manifest(*dir / "MANIFEST.tsv"))
        expected_rows += row.kind == "noninteractive" ? 1 : 0;
    test::TempDir out;
    const auto r = test::run_command(std::string(FRENETIX_CLI_PATH) + " batch '" +
                                     (*dir / "noninteractive").string() + "' --out '" +
                                     out.path().string() + "' --jobs 2");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
    std::ifstream csv(out.path() / "summary.csv");
    std::string line;
    ASSERT_TRUE(std::getline(csv, line));
    const auto header = csv_fields(line);
    const auto col = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        EXPECT_NE(it, header.end()) << name;
        return static_cast<std::size_t>(it - header.begin());
    };
    const std::size_t c_valid = col("valid"), c_file = col("file"), c_status = col("status");
    std::size_t rows = 0;
    int valid = 0;
    std::string unsolved;
    while (std::getline(csv, line)) {
        const auto f = csv_fields(line);
        ++rows;
        if (f.size() > c_valid && f[c_valid] == "true") {
            ++valid;
        } else if (f.size() > c_status) {
            unsolved += "\n  " + f[c_file] + ": " + f[c_status];
        }
    }
    EXPECT_EQ(rows, expected_rows);  // every scenario has a row, crashed or not
    const int figure = shipped_figure("noninteractive_valid");
    EXPECT_GE(valid, figure) << "unsolved:" << unsolved;
    std::cout << "[ corpus ] " << valid << " of " << rows << " valid (shipped figure " << figure
              << ")" << unsolved << "\n";
}

}  // namespace
}  // namespace frenetix
