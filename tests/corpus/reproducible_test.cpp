// The same scenario, configuration and binary give the same solution file whatever the machine's
// load and the thread count: the cycle budget counts work, not time. Checked on corpus scenarios
// whose cycles the budget cuts (a run that cut none would prove nothing).
#include <csignal>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <frenetix/common/spawn.hpp>

#include "../support/test_support.hpp"

namespace frenetix {
namespace {

/// Busy processes beside the test, started and ended by PID.
class BusyProcesses {
  public:
    explicit BusyProcesses(int n) {
        for (int k = 0; k < n; ++k) {
            SpawnRequest r;
            r.argv = {"/bin/sh", "-c", "while :; do :; done"};
            r.die_with_parent = true;
            pids_.push_back(spawn_process(r));
        }
    }
    ~BusyProcesses() {
        for (const pid_t p : pids_) {
            ::kill(p, SIGKILL);
            ::waitpid(p, nullptr, 0);
        }
    }
    BusyProcesses(const BusyProcesses&) = delete;
    BusyProcesses& operator=(const BusyProcesses&) = delete;

  private:
    std::vector<pid_t> pids_;
};

struct Planned {
    std::string solution;  ///< the file's bytes
    nlohmann::json line;   ///< plan's JSON line
};

Planned plan(const std::filesystem::path& scenario, const std::filesystem::path& out, int threads) {
    const auto r = test::run_command(
        "SOURCE_DATE_EPOCH=1766361600 " + std::string(FRENETIX_CLI_PATH) + " plan '" +
        scenario.string() + "' --out '" + out.string() + "' --threads " + std::to_string(threads));
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
    Planned p;
    p.line = nlohmann::json::parse(r.out.substr(0, r.out.find('\n')));
    const std::string id = scenario.stem().string();
    p.solution = test::read_text(out / ("solution_KS1:TR1:" + id + ":2020a.xml"));
    return p;
}

TEST(Reproducible, BudgetBoundScenariosPlanTheSameUnderLoadAndOnOneOrTwoThreads) {
    const auto dir = test::corpus_dir();
    if (!dir) {
        GTEST_SKIP() << "scenario corpus not found: set FRENETIX_SCENARIOS or provide "
                        "../shared/scenarios";
    }
    test::TempDir out;
    for (const char* id : {"DEU_Moelln-12_1_T-1", "ESP_Monzon-3_1_T-1", "C-DEU_B471-1_3_T-1"}) {
        const auto scenario = *dir / "noninteractive" / (std::string(id) + ".xml");
        if (!std::filesystem::exists(scenario)) {
            ADD_FAILURE() << scenario
                          << " is no longer in the corpus: pick another whose "
                             "cycles the budget cuts";
            continue;
        }
        const Planned quiet = plan(scenario, out.path() / id / "quiet", 2);
        EXPECT_GT(quiet.line["over_budget"].get<int>(), 0)
            << id << ": the budget cut no cycle here, so this proves nothing";
        Planned loaded;
        {
            const BusyProcesses busy(2);
            loaded = plan(scenario, out.path() / id / "loaded", 2);
        }
        const Planned one = plan(scenario, out.path() / id / "one_thread", 1);
        EXPECT_EQ(loaded.solution, quiet.solution) << id << ": two busy processes beside";
        EXPECT_EQ(one.solution, quiet.solution) << id << ": one thread";
        for (const Planned* p : std::vector<const Planned*>{&loaded, &one}) {
            EXPECT_EQ(p->line["over_budget"], quiet.line["over_budget"]) << id;
            EXPECT_EQ(p->line["cycle_work_max"], quiet.line["cycle_work_max"]) << id;
            EXPECT_EQ(p->line["cost"], quiet.line["cost"]) << id;
            EXPECT_EQ(p->line["time_limit_hit"], false) << id;
        }
    }
}

}  // namespace
}  // namespace frenetix
