// frenetix check against the public CommonRoad checker's own verdicts on real corpus solutions
// (../shared/checker-verdicts: crafted manoeuvres and earlier planner outputs, judged by
// commonroad-drivability-checker). Validity and every sub-check must agree on every solution.
// The TR1 terms are compared at 1e-6 relative; how many may still differ per term is a ratchet
// kept in tests/data/checker_tr1_disagreements.tsv, so the count can only go down.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <frenetix/checks/solution_checker.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/costs/tr1.hpp>
#include <frenetix/costs/tr1_cost.hpp>
#include <frenetix/scenario/solution.hpp>
#include <frenetix/scenario/xml_reader.hpp>

#include "../support/test_support.hpp"

namespace frenetix::checks {
namespace {

namespace fs = std::filesystem;
const fs::path kVehicles = FRENETIX_TEST_CONFIG_DIR "/vehicles";

std::optional<fs::path> verdicts_dir() {
    const char* env = std::getenv("FRENETIX_CHECKER_VERDICTS");
    fs::path dir;
    if (env && *env) {
        dir = env;
    } else if (const auto corpus = test::corpus_dir()) {
        dir = *corpus / ".." / "checker-verdicts";
    }
    if (!dir.empty() && fs::is_regular_file(dir / "verdicts.json"))
        return dir;
    return std::nullopt;
}

struct Judged {
    std::string file;
    nlohmann::json ref;
    SolutionVerdict ours;
    bool cost_computed = true;
    std::string cost_reason;
    costs::Tr1Cost cost{};
};

/// Judges every solution in verdicts.json once (scenarios cached), for all tests below.
const std::vector<Judged>& judged() {
    static const std::vector<Judged> all = [] {
        std::vector<Judged> out;
        const auto dir = verdicts_dir();
        if (!dir)
            return out;
        std::ifstream in(*dir / "verdicts.json");
        const nlohmann::json verdicts = nlohmann::json::parse(in);
        std::map<std::string, scenario::Scenario> scenarios;
        for (const auto& [file, ref] : verdicts.items()) {
            const std::string sc = ref.at("scenario").get<std::string>();
            auto it = scenarios.find(sc);
            if (it == scenarios.end())
                it = scenarios.emplace(sc, scenario::read_scenario(*test::corpus_dir() / sc)).first;
            const scenario::Scenario& s = it->second;
            const auto sol = scenario::read_solution(*dir / file);
            Judged j{file, ref, check_solution(s, sol, kVehicles, RoadConfig{}), true, {}, {}};
            costs::Tr1Cost sum{};
            for (const auto& pp : sol.problems) {
                const auto veh = load_vehicle(kVehicles, pp.vehicle_type);
                const auto c = costs::compute_tr1(s, pp.states, veh.width, costs::Tr1Weights{});
                if (!c.computed) {
                    j.cost_computed = false;
                    j.cost_reason = c.reason;
                    break;
                }
                sum.jerk_lon += c.jerk_lon;
                sum.steering_rate += c.steering_rate;
                sum.distance_obstacles += c.distance_obstacles;
                sum.lane_center += c.lane_center;
            }
            j.cost = sum;
            out.push_back(std::move(j));
        }
        return out;
    }();
    return all;
}

class CheckerVerdicts : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!test::corpus_dir() || !verdicts_dir()) {
            GTEST_SKIP() << "public-checker verdicts not found: set FRENETIX_CHECKER_VERDICTS or "
                            "provide ../shared/checker-verdicts (and the scenario corpus)";
        }
    }
};

TEST_F(CheckerVerdicts, ValidityAndEverySubCheckAgreeOnEverySolution) {
    ASSERT_FALSE(judged().empty());
    int compared = 0, checks_compared = 0;
    for (const auto& j : judged()) {
        const auto& valid = j.ref.at("valid");
        if (valid.is_null())
            continue;  // the public checker itself failed on this file
        ++compared;
        EXPECT_EQ(j.ours.valid(), valid.get<bool>()) << j.file << ": " << [&] {
            std::string r;
            for (const auto& x : j.ours.reasons)
                r += "\n  ours: " + x;
            for (const auto& x : j.ref.at("reasons"))
                r += "\n  public: " + x.get<std::string>();
            return r;
        }();
        if (!j.ref.contains("checks") || j.ref.at("checks").is_null())
            continue;
        const auto& c = j.ref.at("checks");
        auto expect = [&](const char* name, bool ours) {
            if (!c.contains(name) || c.at(name).is_null())
                return;
            ++checks_compared;
            EXPECT_EQ(ours, c.at(name).get<bool>()) << j.file << ": " << name;
        };
        expect("solved_all_problems", j.ours.all_problems_solved);
        expect("starts_at_correct_state", j.ours.initial_state);
        expect("goal_reached", j.ours.goal_reached);
        expect("road_boundary_collision_free", j.ours.on_road);
        expect("kinematically_feasible", j.ours.feasible);
        // Ours folds obstacle and ego-ego collisions into one check.
        if (c.contains("obstacle_collision_free") && c.contains("ego_collision_free") &&
            !c.at("obstacle_collision_free").is_null() && !c.at("ego_collision_free").is_null()) {
            ++checks_compared;
            EXPECT_EQ(j.ours.collision_free, c.at("obstacle_collision_free").get<bool>() &&
                                                 c.at("ego_collision_free").get<bool>())
                << j.file << ": collision";
        }
    }
    std::cout << "[ verdicts ] " << compared << " solutions, " << checks_compared
              << " sub-checks compared\n";
}

std::map<std::string, int> allowed_disagreements() {
    std::ifstream in(FRENETIX_TEST_DATA_DIR "/checker_tr1_disagreements.tsv");
    std::map<std::string, int> m;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream row(line);
        std::string term;
        int n = 0;
        if (row >> term >> n)
            m[term] = n;
    }
    return m;
}

TEST_F(CheckerVerdicts, Tr1TermsAgreeWithinOneMillionthOrTheRatchetHolds) {
    const auto allowed = allowed_disagreements();
    ASSERT_EQ(allowed.size(), 6u) << "tests/data/checker_tr1_disagreements.tsv needs Jlon, SR, D, "
                                     "LC, uncomputed, overcomputed";
    std::map<std::string, int> differing;
    std::map<std::string, std::string> worst;
    std::map<std::string, double> worst_rel;
    int compared = 0;
    for (const auto& j : judged()) {
        const auto& raw = j.ref.at("partial_costs_raw");
        // The public checker records a cost it could not compute as null, an empty object or
        // an object of nulls.
        bool public_computed = false;
        if (raw.is_object()) {
            for (const auto& [name, v] : raw.items())
                public_computed = public_computed || !v.is_null();
        }
        // Computable exactly where the public checker computes it: both directions count.
        if (public_computed && !j.cost_computed) {
            ++differing["uncomputed"];
            worst["uncomputed"] = j.file + ": " + j.cost_reason;
            continue;
        }
        if (!public_computed && j.cost_computed) {
            ++differing["overcomputed"];
            worst["overcomputed"] = j.file;
            continue;
        }
        if (!public_computed)
            continue;
        ++compared;
        const std::pair<const char*, double> terms[] = {{"Jlon", j.cost.jerk_lon},
                                                        {"SR", j.cost.steering_rate},
                                                        {"D", j.cost.distance_obstacles},
                                                        {"LC", j.cost.lane_center}};
        for (const auto& [name, ours] : terms) {
            if (!raw.contains(name) || raw.at(name).is_null())
                continue;
            const double ref = raw.at(name).get<double>();
            const double rel = std::abs(ours - ref) / std::max(std::abs(ref), 1e-12);
            if (std::abs(ours - ref) > 1e-12 && rel > 1e-6) {
                ++differing[name];
                if (rel > worst_rel[name]) {
                    worst_rel[name] = rel;
                    worst[name] = j.file + " (ours " + std::to_string(ours) + ", public " +
                                  std::to_string(ref) + ")";
                }
            }
        }
    }
    for (const auto& [name, limit] : allowed) {
        EXPECT_LE(differing[name], limit)
            << name << ": more solutions than the recorded " << limit
            << " differ from the public checker by over 1e-6; worst " << worst[name];
        std::cout << "[ tr1 ] " << name << ": " << differing[name] << " of " << compared
                  << " differ by over 1e-6 (ratchet " << limit << ")"
                  << (worst[name].empty() ? "" : "; worst " + worst[name]) << "\n";
    }
}

}  // namespace
}  // namespace frenetix::checks
