// The fallback ladder's share of the cycles and the collisions' kinds over a batch, from the
// JSON line each scenario's process printed (the batch keeps it as <scenario>/result.json).
#include "summary_ladder.hpp"

#include <array>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include <frenetix/planner/cycle.hpp>

#include "batch_util.hpp"

namespace frenetix::cli {

namespace fs = std::filesystem;

std::string ladder_report(const std::vector<fs::path>& dirs, const std::vector<SummaryRow>& rows) {
    std::set<std::string> ids;
    for (const auto& r : rows)
        ids.insert(r[col_benchmark_id]);
    std::array<double, planner::kRungCount> decided{};
    std::size_t results = 0, collisions = 0, from_behind = 0, unknown = 0;
    for (const auto& dir : dirs) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            std::ifstream in(entry.path() / "result.json");
            if (!in)
                continue;
            const std::string json{std::istreambuf_iterator<char>(in), {}};
            if (!ids.count(json_field(json, "benchmark_id")))
                continue;  // a scenario of an earlier run, not in this summary
            ++results;
            for (std::size_t k = 0; k < planner::kRungCount; ++k) {
                const std::string n =
                    json_field(json, std::string(to_string(static_cast<planner::Rung>(k))));
                if (const auto v = field_number(n))
                    decided[k] += *v;
            }
            if (json_field(json, "status") == "collision") {
                ++collisions;
                const std::string behind = json_field(json, "from_behind");
                from_behind += behind == "true";
                unknown += behind != "true" && behind != "false";
            }
        }
    }
    if (results == 0)
        return {};
    double cycles = 0.0;
    for (const double d : decided)
        cycles += d;
    std::ostringstream o;
    o << "cycles decided by rung (" << fixed(cycles, 0) << " cycles of " << results << " results):";
    for (std::size_t k = 0; k < planner::kRungCount; ++k) {
        o << (k ? ", " : " ") << to_string(static_cast<planner::Rung>(k)) << " "
          << fixed(cycles > 0.0 ? 100.0 * decided[k] / cycles : 0.0, 2) << " %";
    }
    o << "\ncollisions " << collisions << ": from behind (the other vehicle drove into the ego) "
      << from_behind << ", other " << collisions - from_behind - unknown;
    if (unknown > 0)
        o << ", unclassified " << unknown;
    o << "\n";
    return o.str();
}

}  // namespace frenetix::cli
