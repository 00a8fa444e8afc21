// Plans the whole non-interactive corpus with `frenetix batch` (as a user would) and fails when
// fewer scenarios come out valid than the shipped figure in tests/data/corpus_figures.tsv, which
// the README quotes, when the TR1 median rises above its figure, or when fewer than its figure of
// the scenarios FRENETIX solves have a lower TR1 than FRENETIX's, or when more end in a
// collision from behind than its figure. Raise the figures when the planner does better.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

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

/// "KS1:TR1:DEU_Gar-1_2_T-1:2018b" -> "DEU_Gar-1_2_T-1" (the text itself without colons).
std::string scenario_id_of(const std::string& benchmark_id) {
    const auto last = benchmark_id.rfind(':');
    if (last == std::string::npos)
        return benchmark_id;
    const auto first = benchmark_id.rfind(':', last - 1);
    return benchmark_id.substr(first + 1, last - first - 1);
}

std::vector<std::string> split_tabs(const std::string& line) {
    std::vector<std::string> out(1);
    for (const char c : line) {
        if (c == '\t')
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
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

/// The median TR1 of the valid ones must not rise above the shipped figure (in thousandths), and
/// at least the shipped number of the scenarios FRENETIX solves (vehicle type 1,
/// ../shared/reference/frenetix-results.tsv beside the corpus) must have a lower TR1 than its.
void expect_tr1_figures(const std::filesystem::path& corpus,
                        const std::map<std::string, double>& tr1) {
    ASSERT_FALSE(tr1.empty());
    std::vector<double> all;
    for (const auto& [id, cost] : tr1)
        all.push_back(cost);
    std::sort(all.begin(), all.end());
    const std::size_t n = all.size();
    const double median = n % 2 ? all[n / 2] : 0.5 * (all[n / 2 - 1] + all[n / 2]);
    const int median_max = shipped_figure("tr1_median_max_milli");
    EXPECT_LE(median * 1000.0, median_max) << "corpus TR1 median " << median;
    const auto reference = corpus / ".." / "reference" / "frenetix-results.tsv";
    if (!std::filesystem::exists(reference)) {
        std::cout << "[ corpus ] " << reference << " absent: FRENETIX comparison skipped\n";
        return;
    }
    std::ifstream in(reference);
    std::string line;
    int both = 0, lower = 0;
    std::string not_lower;
    while (std::getline(in, line)) {
        const auto f = split_tabs(line);
        // benchmark_id, vehicle_type, planner_status, valid, reasons, tr1_report_weights, ...
        if (line.empty() || line[0] == '#' || f.size() < 6 || f[1] != "1" || f[3] != "true")
            continue;
        // By scenario ID: the format suffix may differ (a 2018b file's solution says 2020a).
        const auto ours = tr1.find(scenario_id_of(f[0]));
        if (ours == tr1.end())
            continue;
        ++both;
        if (ours->second < std::stod(f[5]))
            ++lower;
        else
            not_lower += "\n  " + f[0] + ": " + std::to_string(ours->second) + " vs " + f[5];
    }
    const int lower_min = shipped_figure("below_frenetix");
    EXPECT_GE(lower, lower_min) << "not lower:" << not_lower;
    std::cout << "[ corpus ] TR1 median " << median << "; lower than FRENETIX on " << lower
              << " of " << both << " (shipped figure " << lower_min << ")" << not_lower << "\n";
}

/// No more runs may end in a collision from behind (the other vehicle driving into the ego, as
/// `plan`'s JSON classifies it in each scenario's result.json) than the shipped figure.
void expect_from_behind_figure(const std::filesystem::path& batch_out) {
    int from_behind = 0;
    std::string which;
    for (const auto& entry : std::filesystem::directory_iterator(batch_out)) {
        std::ifstream in(entry.path() / "result.json");
        if (!in)
            continue;
        const std::string json((std::istreambuf_iterator<char>(in)), {});
        if (json.find("\"from_behind\": true") != std::string::npos) {
            ++from_behind;
            which += " " + entry.path().filename().string();
        }
    }
    EXPECT_LE(from_behind, shipped_figure("from_behind_max")) << "hit from behind:" << which;
    std::cout << "[ corpus ] " << from_behind << " ending in a collision from behind\n";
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
    const std::size_t c_valid = col("valid"), c_file = col("file"), c_status = col("status"),
                      c_id = col("benchmark_id"), c_tr1 = col("TR1");
    std::size_t rows = 0;
    int valid = 0;
    std::string unsolved;
    std::map<std::string, double> tr1;  // valid ones, by scenario ID
    while (std::getline(csv, line)) {
        const auto f = csv_fields(line);
        ++rows;
        if (f.size() > std::max(c_valid, std::max(c_id, c_tr1)) && f[c_valid] == "true") {
            ++valid;
            if (!f[c_tr1].empty())
                tr1[scenario_id_of(f[c_id])] = std::stod(f[c_tr1]);
        } else if (f.size() > c_status) {
            unsolved += "\n  " + f[c_file] + ": " + f[c_status];
        }
    }
    EXPECT_EQ(rows, expected_rows);  // every scenario has a row, crashed or not
    const int figure = shipped_figure("noninteractive_valid");
    EXPECT_GE(valid, figure) << "unsolved:" << unsolved;
    std::cout << "[ corpus ] " << valid << " of " << rows << " valid (shipped figure " << figure
              << ")" << unsolved << "\n";
    expect_tr1_figures(*dir, tr1);
    expect_from_behind_figure(out.path());
}

}  // namespace
}  // namespace frenetix
