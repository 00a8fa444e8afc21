#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <frenetix/common/parse.hpp>
#include <frenetix/corpus/manifest.hpp>

namespace frenetix::corpus {

std::filesystem::path ManifestRow::scenario_file(const std::filesystem::path& corpus) const {
    if (!path.empty() && path.back() == '/') {
        return corpus / path / (benchmark_id + ".cr.xml");
    }
    return corpus / path;
}

std::vector<ManifestRow> read_manifest(const std::filesystem::path& manifest) {
    std::ifstream in(manifest);
    if (!in) {
        throw std::runtime_error("cannot open " + manifest.string());
    }
    auto split = [](const std::string& line) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, '\t');)
            cells.push_back(c);
        return cells;
    };
    std::string line;
    std::getline(in, line);
    const auto header = split(line);
    auto column = [&](const std::string& name) {
        for (std::size_t i = 0; i < header.size(); ++i) {
            if (header[i] == name)
                return i;
        }
        throw std::runtime_error(manifest.string() + ": no column '" + name + "'");
    };
    const std::size_t c_id = column("benchmark_id"), c_path = column("path"),
                      c_ver = column("format_version"), c_kind = column("kind"),
                      c_lan = column("n_lanelets"), c_dyn = column("n_dynamic_obstacles"),
                      c_sta = column("n_static_obstacles"), c_pp = column("n_planning_problems"),
                      c_dt = column("dt");
    std::vector<ManifestRow> rows;
    int line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty())
            continue;
        const auto cells = split(line);
        auto cell = [&](std::size_t c) -> const std::string& {
            if (c >= cells.size()) {
                throw std::runtime_error(manifest.string() + ":" + std::to_string(line_no) +
                                         ": missing column " + header[c]);
            }
            return cells[c];
        };
        auto count = [&](std::size_t c) {
            auto v = parse_int(cell(c));
            if (!v || *v < 0) {
                throw std::runtime_error(manifest.string() + ":" + std::to_string(line_no) +
                                         ": column " + header[c] + " is not a count");
            }
            return static_cast<std::size_t>(*v);
        };
        ManifestRow r;
        r.benchmark_id = cell(c_id);
        r.path = cell(c_path);
        r.format_version = cell(c_ver);
        r.kind = cell(c_kind);
        r.lanelets = count(c_lan);
        r.dynamic_obstacles = count(c_dyn);
        r.static_obstacles = count(c_sta);
        r.planning_problems = count(c_pp);
        auto dt = parse_real(cell(c_dt));
        if (!dt) {
            throw std::runtime_error(manifest.string() + ":" + std::to_string(line_no) +
                                     ": column dt is not a number");
        }
        r.dt = *dt;
        rows.push_back(std::move(r));
    }
    return rows;
}

std::optional<std::filesystem::path> find_corpus(const std::filesystem::path& fallback) {
    const char* env = std::getenv("FRENETIX_SCENARIOS");
    const std::filesystem::path dir = (env && *env) ? std::filesystem::path(env) : fallback;
    std::error_code ec;
    if (std::filesystem::is_regular_file(dir / "MANIFEST.tsv", ec)) {
        return dir;
    }
    return std::nullopt;
}

}  // namespace frenetix::corpus
