// `frenetix summary`: the summaries of a sharded batch merged into one (every scenario exactly
// once, every shard there and complete), a short report of it, and two summaries (e.g. two
// configurations) compared scenario by scenario.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <frenetix/scenario/atomic_file.hpp>

#include "batch_util.hpp"
#include "commands.hpp"
#include "summary_ladder.hpp"
#include "summary_sweep.hpp"
#include "summary_table.hpp"

namespace frenetix::cli {

namespace fs = std::filesystem;

namespace {

/// What a batch folder says of itself: its rows and, when it wrote one, its scenario list.
struct BatchFolder {
    fs::path dir;
    std::vector<SummaryRow> rows;
    std::optional<Shard> shard;         ///< from scenarios.txt
    std::vector<std::string> expected;  ///< the scenarios it was to plan (scenarios.txt)
};

BatchFolder read_folder(const fs::path& dir) {
    BatchFolder b{dir, read_summary(dir / "summary.csv"), std::nullopt, {}};
    std::ifstream list(dir / "scenarios.txt");
    std::string line;
    if (list && std::getline(list, line)) {
        if (line.rfind("shard ", 0) != 0)
            throw std::invalid_argument((dir / "scenarios.txt").string() +
                                        ": first line is not 'shard K/N'");
        b.shard = parse_shard(line.substr(6));
        while (std::getline(list, line)) {
            if (!line.empty())
                b.expected.push_back(line);
        }
    }
    return b;
}

/// Every shard 1..N of one N exactly once (folders without a scenario list count as whole).
void check_shards(const std::vector<BatchFolder>& folders) {
    std::map<int, const BatchFolder*> seen;
    std::optional<int> count;
    for (const auto& b : folders) {
        if (!b.shard || b.shard->count == 1)
            continue;
        if (count && *count != b.shard->count)
            throw std::invalid_argument(b.dir.string() + ": shard of " +
                                        std::to_string(b.shard->count) + ", the others of " +
                                        std::to_string(*count));
        count = b.shard->count;
        const auto [at, fresh] = seen.emplace(b.shard->index, &b);
        if (!fresh)
            throw std::invalid_argument(
                "shard " + std::to_string(b.shard->index) + "/" + std::to_string(*count) +
                " given twice: " + at->second->dir.string() + " and " + b.dir.string());
    }
    for (int k = 1; count && k <= *count; ++k) {
        if (!seen.contains(k))
            throw std::invalid_argument("shard " + std::to_string(k) + "/" +
                                        std::to_string(*count) + " is missing");
    }
}

/// The rows of all folders, sorted by file; refuses a scenario twice or one without a row.
std::vector<SummaryRow> merge(const std::vector<BatchFolder>& folders) {
    check_shards(folders);
    std::map<std::string, std::pair<SummaryRow, const BatchFolder*>> by_file;
    for (const auto& b : folders) {
        for (const auto& row : b.rows) {
            const auto [at, fresh] = by_file.emplace(row[col_file], std::pair{row, &b});
            if (!fresh)
                throw std::invalid_argument(
                    row[col_file] + " is in two summaries: " + at->second.second->dir.string() +
                    " and " + b.dir.string());
        }
    }
    for (const auto& b : folders) {
        std::vector<std::string> missing;
        for (const auto& f : b.expected) {
            if (!by_file.contains(f))
                missing.push_back(f);
        }
        if (!missing.empty())
            throw std::invalid_argument(b.dir.string() + ": " + std::to_string(missing.size()) +
                                        " of its " + std::to_string(b.expected.size()) +
                                        " scenarios have no row (first: " + missing.front() +
                                        "); run that batch again with the same --out (it resumes)");
    }
    std::vector<SummaryRow> rows;
    for (auto& [file, entry] : by_file)
        rows.push_back(std::move(entry.first));
    return rows;
}

/// Counts by status, validity, TR1 over the valid ones, cycle times and scenario seconds.
std::string report(const std::vector<SummaryRow>& rows) {
    std::map<std::string, std::size_t> statuses;
    std::size_t valid = 0;
    std::vector<double> tr1, cycle_median;
    double cycle_max = 0.0, seconds = 0.0;
    for (const auto& r : rows) {
        ++statuses[r[col_status]];
        if (r[col_valid] == "true") {
            ++valid;
            if (const auto t = field_number(r[col_tr1]))
                tr1.push_back(*t);
        }
        if (const auto c = field_number(r[col_cycle_ms_median]))
            cycle_median.push_back(*c);
        if (const auto c = field_number(r[col_cycle_ms_max]))
            cycle_max = std::max(cycle_max, *c);
        if (const auto s = field_number(r[col_seconds]))
            seconds += *s;
    }
    std::ostringstream o;
    o << "scenarios " << rows.size() << "\nstatus:";
    for (const auto& [status, n] : statuses)
        o << " " << status << " " << n;
    const double share =
        rows.empty() ? 0.0 : 100.0 * static_cast<double>(valid) / static_cast<double>(rows.size());
    o << "\nvalid " << valid << " (" << fixed(share, 1) << " %)\n";
    if (!tr1.empty()) {
        const double mean =
            std::accumulate(tr1.begin(), tr1.end(), 0.0) / static_cast<double>(tr1.size());
        o << "TR1 over the " << tr1.size() << " valid with a TR1: mean " << fixed(mean, 4)
          << ", median " << fixed(median(tr1), 4) << "\n";
    }
    o << "cycle: median of the scenarios' median cycles " << fixed(median(cycle_median), 2)
      << " ms, slowest cycle " << fixed(cycle_max, 1) << " ms\n";
    o << "scenario seconds (each scenario's planning time, summed) " << fixed(seconds, 1) << "\n";
    return o.str();
}

/// A and B scenario by scenario (by file): a TSV table, and a count of what changed.
std::pair<std::string, std::string> compare(const std::vector<SummaryRow>& a,
                                            const std::vector<SummaryRow>& b) {
    std::map<std::string, const SummaryRow*> in_b;
    for (const auto& r : b)
        in_b.emplace(r[col_file], &r);
    std::string table = "file\tstatus_a\tstatus_b\tvalid_a\tvalid_b\tTR1_a\tTR1_b\tTR1_b-a\n";
    std::size_t both = 0, only_a = 0, only_b = 0, lower = 0, higher = 0, missing = 0;
    for (const auto& ra : a) {
        const auto it = in_b.find(ra[col_file]);
        if (it == in_b.end()) {
            ++missing;
            continue;
        }
        const SummaryRow& rb = *it->second;
        in_b.erase(it);
        const bool va = ra[col_valid] == "true", vb = rb[col_valid] == "true";
        both += va && vb;
        only_a += va && !vb;
        only_b += !va && vb;
        std::string delta;
        const auto ta = field_number(ra[col_tr1]), tb = field_number(rb[col_tr1]);
        if (va && vb && ta && tb) {
            delta = fixed(*tb - *ta, 6);
            lower += *tb < *ta;
            higher += *tb > *ta;
        }
        table += ra[col_file] + "\t" + ra[col_status] + "\t" + rb[col_status] + "\t" +
                 ra[col_valid] + "\t" + rb[col_valid] + "\t" + ra[col_tr1] + "\t" + rb[col_tr1] +
                 "\t" + delta + "\n";
    }
    std::ostringstream o;
    o << "valid in both " << both << ", only in A " << only_a << ", only in B " << only_b
      << "; TR1 (valid in both) lower in B " << lower << ", higher " << higher << ", equal "
      << both - lower - higher << "\n";
    if (missing + in_b.size() > 0)
        o << "not in both: " << missing << " only in A's summary, " << in_b.size()
          << " only in B's\n";
    return {table, o.str()};
}

/// LABEL=DIR, or DIR labelled by its name (its parent's for a folder named "merged", the layout
/// tools/slurm/submit.sh writes).
SweepRun sweep_run(const std::string& arg) {
    const auto eq = arg.find('=');
    if (eq != std::string::npos && eq > 0 && arg.substr(0, eq).find('/') == std::string::npos)
        return {arg.substr(0, eq), merge({read_folder(arg.substr(eq + 1))})};
    fs::path dir = fs::path(arg).lexically_normal();
    if (!dir.has_filename())
        dir = dir.parent_path();
    const std::string label = dir.filename() == "merged" && dir.has_parent_path()
                                  ? dir.parent_path().filename().string()
                                  : dir.filename().string();
    return {label, merge({read_folder(dir)})};
}

int run_summary(const std::vector<std::string>& dirs, const std::string& out, bool comparing,
                bool sweeping) {
    if (comparing && sweeping)
        throw std::invalid_argument("--compare and --sweep exclude each other");
    if (sweeping) {
        std::vector<SweepRun> runs;
        for (const auto& d : dirs)
            runs.push_back(sweep_run(d));
        const auto [table, text] = sweep_table(runs);
        fs::create_directories(out);
        write_file_atomically(fs::path(out) / "sweep.tsv", table);
        write_file_atomically(fs::path(out) / "sweep.txt", text);
        std::cout << text;
        return kExitOk;
    }
    if (comparing) {
        if (dirs.size() != 2)
            throw std::invalid_argument("--compare takes two summary folders, A and B");
        const auto a = merge({read_folder(dirs[0])});
        const auto b = merge({read_folder(dirs[1])});
        const auto [table, counts] = compare(a, b);
        fs::create_directories(out);
        write_file_atomically(fs::path(out) / "compare.tsv", table);
        std::cout << counts;
        return kExitOk;
    }
    std::vector<BatchFolder> folders;
    for (const auto& d : dirs)
        folders.push_back(read_folder(d));
    const auto rows = merge(folders);
    std::string csv = std::string(kSummaryHeader) + "\n";
    for (const auto& r : rows)
        csv += csv_row(r);
    std::vector<fs::path> where;
    for (const auto& f : folders)
        where.push_back(f.dir);
    const std::string text = report(rows) + ladder_report(where, rows);
    fs::create_directories(out);
    write_file_atomically(fs::path(out) / "summary.csv", csv);
    write_file_atomically(fs::path(out) / "report.txt", text);
    std::cout << text;
    return kExitOk;
}

}  // namespace

void add_summary_command(CLI::App& app, Action& action) {
    auto dirs = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    auto comparing = std::make_shared<bool>(false);
    auto sweeping = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand(
        "summary",
        "Merge the summaries of batch folders (e.g. the shards of one batch: --shard K/N) into "
        "DIR/summary.csv (a batch's columns, one row per scenario, sorted by file) and "
        "DIR/report.txt (counts by status, valid count, TR1 mean and median over the valid ones, "
        "median and slowest cycle, scenario seconds; from the folders' result.json files the share "
        "of "
        "cycles each fallback rung decided and the collisions from behind), printed too. Refused "
        "(exit 2, naming "
        "it): a scenario in two folders, a shard missing or given twice, a folder whose "
        "scenarios.txt lists a scenario without a row (a batch cut short: run it again, it "
        "resumes). With --compare A B: DIR/compare.tsv, the two summaries scenario by scenario "
        "(status, validity, TR1 and its change), and the counts of what changed on stdout. With "
        "--sweep [LABEL=]DIR...: DIR/sweep.tsv, two or more summaries (e.g. one per config) side "
        "by side (each one's status and valid TR1, the label of the lowest TR1) and "
        "DIR/sweep.txt, printed too (per summary: valid count, TR1 mean and median, how often "
        "lowest; TR1 medians over the scenarios valid in all). A DIR's label is its name, its "
        "parent's for a folder named merged.");
    cmd->add_option("DIR", *dirs, "batch folders (each with a summary.csv)")->required();
    cmd->add_option("--out", *out, "output folder")->required();
    cmd->add_flag("--compare", *comparing, "compare two summaries (A B) instead of merging");
    cmd->add_flag("--sweep", *sweeping, "put two or more summaries side by side instead");
    cmd->callback([&action, dirs, out, comparing, sweeping] {
        action = [dirs, out, comparing, sweeping] {
            return run_summary(*dirs, *out, *comparing, *sweeping);
        };
    });
}

}  // namespace frenetix::cli
