// A collision classified by where the obstacle was: a rear-end by a follower is the traffic's
// failure to brake, not the planner's to avoid.
#include <cmath>
#include <numbers>

#include <frenetix/checks/collision_kind.hpp>

namespace frenetix::checks {

namespace {

/// The obstacle's state at `step`: its initial state or the trajectory state with that time.
const scenario::State* state_at(const scenario::Obstacle& o, int step) {
    if (o.initial_state && o.initial_state->time.start <= step && step <= o.initial_state->time.end)
        return &*o.initial_state;
    for (const auto& s : o.trajectory) {
        if (s.time.start <= step && step <= s.time.end)
            return &s;
    }
    return nullptr;
}

}  // namespace

std::optional<CollisionKind> classify_collision(const scenario::Scenario& scenario,
                                                const CollisionHit& hit,
                                                const scenario::SolutionState& ego) {
    if (hit.not_finite)
        return std::nullopt;
    const scenario::Obstacle* o = scenario.find_obstacle(hit.obstacle_id);
    const scenario::State* s = o ? state_at(*o, hit.step) : nullptr;
    if (s == nullptr)
        return std::nullopt;
    const Vec2 u{std::cos(ego.orientation), std::sin(ego.orientation)};
    const double behind = dot(s->position - Vec2{ego.x, ego.y}, u);
    const double turn =
        std::remainder(s->orientation.value() - ego.orientation, 2.0 * std::numbers::pi);
    const double speed = s->velocity ? s->velocity->value() : 0.0;
    CollisionKind k;
    k.closing_speed_mps = speed * std::cos(turn) - ego.velocity;
    k.from_behind =
        behind < 0.0 && std::abs(turn) <= std::numbers::pi / 4 && k.closing_speed_mps >= 0.0;
    return k;
}

}  // namespace frenetix::checks
