#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <sys/types.h>

namespace frenetix::cli {

/// The value of `"key": value` in a one-line JSON object as text: strings unescaped without their
/// quotes, numbers/true/false/null as written; empty when the key is absent. Enough for the
/// flat lines `frenetix plan` prints (keys are unique there).
[[nodiscard]] std::string json_field(std::string_view json, std::string_view key);

/// The last line of `text` that starts with '{'.
[[nodiscard]] std::string last_json_line(std::string_view text);

/// RFC 4180 field: quoted when it holds a comma, quote or line break.
[[nodiscard]] std::string csv_field(std::string_view v);
/// The first field of a CSV row (unquoted).
[[nodiscard]] std::string csv_first_field(std::string_view row);

/// Seconds in a duration such as "6h", "90m", "1h30m", "45s", "2.5m" or a plain number of
/// seconds. Throws std::invalid_argument naming the text otherwise.
[[nodiscard]] double parse_duration(std::string_view text);

/// What a scenario probably costs to plan, for ordering a budgeted batch cheap-first: the size in
/// bytes of its file (an interactive folder: of its .cr.xml).
[[nodiscard]] std::uintmax_t scenario_size(const std::filesystem::path& p);

/// Scenarios under the given paths: files as given; folders recursively, every *.xml that is not
/// a SUMO file (.net/.rou/.add/.sumocfg) nor a solution; a folder with a .sumo.cfg and a .cr.xml
/// is one interactive scenario (the folder itself is returned, for `frenetix simulate`). Sorted,
/// without duplicates. Throws std::invalid_argument for a path that does not exist.
[[nodiscard]] std::vector<std::filesystem::path> find_scenarios(
    const std::vector<std::string>& paths);

/// Whether a path find_scenarios returned is an interactive scenario folder.
[[nodiscard]] bool is_interactive(const std::filesystem::path& p);

/// Part K of N of a batch (`--shard K/N`, 1 <= K <= N).
struct Shard {
    int index = 1;
    int count = 1;
};
/// "K/N" with 1 <= K <= N; throws std::invalid_argument naming the text otherwise.
[[nodiscard]] Shard parse_shard(std::string_view text);
/// The name a scenario is sharded by: an interactive folder's name, else the file name without
/// .xml (by CommonRoad's naming, the benchmark ID): renaming or moving the folder it is in does
/// not move it to another shard.
[[nodiscard]] std::string scenario_name(const std::filesystem::path& p);
/// The shard (1..count) a scenario name belongs to: FNV-1a (64 bit) of the name modulo count.
/// Each name's shard depends on the name and the count only, so adding scenarios to a set moves
/// none of the others.
[[nodiscard]] int shard_of(std::string_view name, int count);

/// Starts `args` with spawn_process (its own process group) with stdout into a pipe (returned in
/// out_fd, non-blocking) and stderr into `log`. Returns the pid; throws SpawnError when the
/// program does not start, std::runtime_error when the pipe or the log cannot be opened.

/// The environment variable a batch child finds its batch's PID in (see main()).
inline constexpr const char* kDieWithParentVariable = "FRENETIX_DIE_WITH_PARENT";

[[nodiscard]] pid_t spawn_child(const std::vector<std::string>& args,
                                const std::filesystem::path& log, int& out_fd);

/// Reads whatever the non-blocking descriptor has into `into`.
void drain(int fd, std::string& into);

}  // namespace frenetix::cli
