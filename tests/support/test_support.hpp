#pragma once
// Helpers shared by the test programs: temporary folders, small files, running the CLI, and the
// scenario corpus location.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include <frenetix/scenario/scenario.hpp>

namespace frenetix::test {

/// A fresh folder under the system temp dir, removed with everything in it on destruction.
class TempDir {
  public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    /// Writes `content` to `name` inside the folder and returns the full path.
    std::filesystem::path write(const std::string& name, std::string_view content) const;

  private:
    std::filesystem::path path_;
};

[[nodiscard]] std::string read_text(const std::filesystem::path& file);

struct CommandResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};
/// Runs a shell command line, capturing stdout and stderr separately.
[[nodiscard]] CommandResult run_command(const std::string& command_line);

/// The scenario corpus (FRENETIX_SCENARIOS or ../shared/scenarios beside the source tree), or
/// nullopt when it is absent.
[[nodiscard]] std::optional<std::filesystem::path> corpus_dir();

/// A small, valid 2020a scenario written by hand for the reader tests: two lanelets (1 -> 2, 3 to
/// the left of 1), a speed sign, a traffic light, an intersection, a static and a dynamic
/// obstacle, and a planning problem with a lanelet goal and a shape goal. Tests mutate it with
/// replace_once to make malformed variants.
[[nodiscard]] std::string small_scenario_xml();

/// A small 2018b scenario: one lanelet with a <speedLimit> (13.4112 m/s), a dynamic obstacle
/// (id 6, an occupancy set with a closed polygon) listed before a static one (id 5), and a
/// time-only goal; tags "highway multi_lane".
[[nodiscard]] std::string small_2018b_xml();

/// A straight two-lane road (lanelets 1 at y = 0 and 2 at y = 3.5, x 0..200), benchmark ID
/// ZAM_CheckTest-1_1_T-1, planning problem 7 starting at (10, 0) with 10 m/s, goal x in
/// [100, 120] until step 120; with_car adds car 50 standing at (60, 0) for steps 0..120.
[[nodiscard]] scenario::Scenario straight_road_scenario(bool with_car);

/// A planning problem `id` starting at `position` (the vehicle centre) heading `heading` with
/// `speed`, no yaw rate or slip angle, time 0; no goal state yet.
[[nodiscard]] scenario::PlanningProblem planning_problem(int id, Vec2 position, double heading,
                                                         double speed);

/// Replaces the single occurrence of `from` in `text`; fails the test (throws) when `from` does
/// not occur exactly once, so a fixture edit can never silently test nothing.
[[nodiscard]] std::string replace_once(std::string text, std::string_view from,
                                       std::string_view to);

}  // namespace frenetix::test
