// Plans the embedded default scenario through the installed library and checks the result:
// usage `consumer CONFIG_DIR` (the install tree's share/frenetix/configs).
#include <cstdio>
#include <exception>
#include <filesystem>

#include <frenetix/planner/solve.hpp>
#include <frenetix/scenario/default_scenario.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer CONFIG_DIR\n");
        return 2;
    }
    try {
        const std::filesystem::path configs = argv[1];
        const auto cfg = frenetix::planner::load_plan_config(configs / "planner.yaml", 1);
        const auto solved =
            frenetix::planner::solve(frenetix::scenario::make_default_scenario(), cfg);
        std::size_t cycles = 0;
        for (const auto& p : solved.run.problems)
            cycles += p.cycles;
        std::printf("valid %d, TR1 %.6f, %zu problem(s), %zu cycles, first state at step %d\n",
                    solved.judgement.verdict.valid() ? 1 : 0, solved.judgement.cost.total,
                    solved.run.problems.size(), cycles,
                    solved.run.problems.empty() || solved.run.problems[0].states.empty()
                        ? -1
                        : solved.run.problems[0].states[0].time);
        return solved.judgement.verdict.valid() && cycles > 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
}
