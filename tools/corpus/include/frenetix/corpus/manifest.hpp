#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

/// The shared scenario corpus (../shared/scenarios) as the tests and benchmarks read it; not part
/// of the installed libraries.
namespace frenetix::corpus {

/// One row of a scenario corpus' MANIFEST.tsv (tab-separated, header row, columns named below).
struct ManifestRow {
    std::string benchmark_id;
    std::string path;  ///< relative to the corpus folder; interactive rows name a folder ("…/")
    std::string format_version;
    std::string kind;  ///< "noninteractive" or "interactive"
    std::size_t lanelets = 0;
    std::size_t dynamic_obstacles = 0;
    std::size_t static_obstacles = 0;
    std::size_t planning_problems = 0;
    double dt = 0.0;

    /// The scenario XML of the row: the file itself, or `<folder>/<ID>.cr.xml` for interactive
    /// rows.
    [[nodiscard]] std::filesystem::path scenario_file(const std::filesystem::path& corpus) const;
};

/// Reads MANIFEST.tsv. Throws std::runtime_error naming the file, line and column on bad rows.
[[nodiscard]] std::vector<ManifestRow> read_manifest(const std::filesystem::path& manifest);

/// The corpus folder: $FRENETIX_SCENARIOS when set, else `fallback`; nullopt when the chosen folder
/// has no MANIFEST.tsv.
[[nodiscard]] std::optional<std::filesystem::path> find_corpus(
    const std::filesystem::path& fallback);

}  // namespace frenetix::corpus
