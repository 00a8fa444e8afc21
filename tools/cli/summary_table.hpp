#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace frenetix::cli {

/// The columns of a batch's summary.csv, in order.
inline constexpr std::string_view kSummaryHeader =
    "file,benchmark_id,status,valid,TR1,jerk_lon,steering_rate,distance_obstacles,lane_center,"
    "steps,cycle_ms_median,cycle_ms_max,min_clearance_m,seconds,message";
inline constexpr std::size_t kSummaryColumns = 15;
/// Column indices used when merging and comparing.
enum SummaryColumn : std::size_t {
    col_file = 0,
    col_benchmark_id = 1,
    col_status = 2,
    col_valid = 3,
    col_tr1 = 4,
    col_cycle_ms_median = 10,
    col_cycle_ms_max = 11,
    col_seconds = 13,
};

using SummaryRow = std::vector<std::string>;

/// The rows of RFC 4180 text (fields quoted where they hold a comma, quote or line break, a
/// quote doubled inside). Throws std::invalid_argument naming `origin` and the line of an
/// unterminated quote.
[[nodiscard]] std::vector<SummaryRow> parse_csv(std::string_view text, const std::string& origin);

/// A batch's summary.csv without its header. Throws std::invalid_argument naming the file when
/// it cannot be read, its header is not a batch's, or a row has the wrong number of fields.
[[nodiscard]] std::vector<SummaryRow> read_summary(const std::filesystem::path& csv);

/// One row as CSV text with its line break (csv_field for each field).
[[nodiscard]] std::string csv_row(const SummaryRow& row);

/// A field's number, or none when it is empty or not wholly a number.
[[nodiscard]] std::optional<double> field_number(const std::string& field);

/// The median (the mean of the middle two for an even count); 0 for none.
[[nodiscard]] double median(std::vector<double> v);

/// `v` with `digits` digits after the point.
[[nodiscard]] std::string fixed(double v, int digits);

}  // namespace frenetix::cli
