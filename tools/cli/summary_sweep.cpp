#include "summary_sweep.hpp"

#include <cstddef>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace frenetix::cli {

namespace {

/// A run's TR1 for a scenario when the run's solution is valid.
std::optional<double> valid_tr1(const SummaryRow& row) {
    return row[col_valid] == "true" ? field_number(row[col_tr1]) : std::nullopt;
}

double mean(const std::vector<double>& v) {
    return v.empty() ? 0.0
                     : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

std::pair<std::string, std::string> sweep_table(const std::vector<SweepRun>& runs) {
    if (runs.size() < 2)
        throw std::invalid_argument("a sweep compares at least two summaries");
    std::set<std::string> labels;
    for (const auto& r : runs) {
        if (!labels.insert(r.label).second)
            throw std::invalid_argument("the label '" + r.label + "' is given twice");
    }
    // Per scenario (by file), each run's row or none.
    std::map<std::string, std::vector<const SummaryRow*>> by_file;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        for (const auto& row : runs[k].rows) {
            auto& slot = by_file[row[col_file]];
            slot.resize(runs.size(), nullptr);
            slot[k] = &row;
        }
    }
    std::string table = "file";
    for (const auto& r : runs)
        table += "\tstatus " + r.label + "\tTR1 " + r.label;
    table += "\tbest\n";
    const std::size_t n = runs.size();
    std::vector<std::size_t> valid(n, 0), best(n, 0), absent(n, 0);
    std::vector<std::vector<double>> tr1(n), tr1_common(n);
    std::size_t in_all = 0;
    for (const auto& [file, rows] : by_file) {
        table += file;
        std::vector<std::optional<double>> t(n);
        for (std::size_t k = 0; k < n; ++k) {
            if (rows[k] == nullptr) {
                ++absent[k];
                table += "\t-\t";
                continue;
            }
            t[k] = valid_tr1(*rows[k]);
            valid[k] += rows[k]->at(col_valid) == "true";
            if (t[k])
                tr1[k].push_back(*t[k]);
            table += "\t" + rows[k]->at(col_status) + "\t" + (t[k] ? rows[k]->at(col_tr1) : "");
        }
        std::optional<double> lowest;
        bool everywhere = true;
        for (const auto& x : t) {
            everywhere = everywhere && x.has_value();
            if (x && (!lowest || *x < *lowest))
                lowest = x;
        }
        std::string winners;
        for (std::size_t k = 0; k < n && lowest; ++k) {
            if (t[k] && *t[k] == *lowest) {
                ++best[k];
                winners += (winners.empty() ? "" : ",") + runs[k].label;
            }
        }
        if (everywhere) {
            ++in_all;
            for (std::size_t k = 0; k < n; ++k)
                tr1_common[k].push_back(*t[k]);
        }
        table += "\t" + winners + "\n";
    }
    std::ostringstream o;
    o << "summaries " << n << ", scenarios " << by_file.size() << "\n";
    for (std::size_t k = 0; k < n; ++k) {
        o << runs[k].label << ": valid " << valid[k] << ", TR1 over its valid mean "
          << fixed(mean(tr1[k]), 4) << " median " << fixed(median(tr1[k]), 4) << ", lowest TR1 in "
          << best[k];
        if (absent[k] > 0)
            o << ", no row for " << absent[k];
        o << "\n";
    }
    o << "valid with a TR1 in every summary " << in_all << "; TR1 median over them:";
    for (std::size_t k = 0; k < n; ++k)
        o << " " << runs[k].label << " " << fixed(median(tr1_common[k]), 4);
    o << "\n";
    return {table, o.str()};
}

}  // namespace frenetix::cli
