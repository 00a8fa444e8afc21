#include "summary_table.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "batch_util.hpp"

namespace frenetix::cli {

namespace fs = std::filesystem;

std::vector<SummaryRow> parse_csv(std::string_view text, const std::string& origin) {
    std::vector<SummaryRow> rows;
    SummaryRow row;
    std::string field;
    bool quoted = false, any = false;
    std::size_t line = 1, quote_line = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                line += c == '\n' ? 1 : 0;
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
            quote_line = line;
            any = true;
        } else if (c == ',') {
            row.push_back(std::move(field));
            field.clear();
            any = true;
        } else if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')
                ++i;
            if (any || !field.empty()) {
                row.push_back(std::move(field));
                rows.push_back(std::move(row));
            }
            field.clear();
            row.clear();
            any = false;
            ++line;
        } else {
            field += c;
            any = true;
        }
    }
    if (quoted)
        throw std::invalid_argument(origin + ":" + std::to_string(quote_line) +
                                    ": a quoted field is not closed");
    if (any || !field.empty()) {
        row.push_back(std::move(field));
        rows.push_back(std::move(row));
    }
    return rows;
}

std::vector<SummaryRow> read_summary(const fs::path& csv) {
    std::ifstream in(csv, std::ios::binary);
    if (!in)
        throw std::invalid_argument(csv.string() + ": cannot be read (no batch summary there)");
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    std::vector<SummaryRow> rows = parse_csv(text, csv.string());
    if (rows.empty() || csv_row(rows.front()) != std::string(kSummaryHeader) + "\n")
        throw std::invalid_argument(csv.string() + ": not a frenetix batch summary (header)");
    rows.erase(rows.begin());
    for (std::size_t k = 0; k < rows.size(); ++k) {
        if (rows[k].size() != kSummaryColumns) {
            throw std::invalid_argument(csv.string() + ": row " + std::to_string(k + 1) + " has " +
                                        std::to_string(rows[k].size()) + " fields, not " +
                                        std::to_string(kSummaryColumns));
        }
    }
    return rows;
}

std::string csv_row(const SummaryRow& row) {
    std::string out;
    for (std::size_t k = 0; k < row.size(); ++k) {
        if (k > 0)
            out += ',';
        out += csv_field(row[k]);
    }
    return out + "\n";
}

std::optional<double> field_number(const std::string& field) {
    if (field.empty())
        return std::nullopt;
    try {
        std::size_t used = 0;
        const double v = std::stod(field, &used);
        return used == field.size() ? std::optional(v) : std::nullopt;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

double median(std::vector<double> v) {
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

}  // namespace frenetix::cli
