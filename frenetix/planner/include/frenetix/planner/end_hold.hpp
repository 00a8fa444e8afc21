#pragma once

namespace frenetix::planner {

/// A preference for plans that end where the ego could stop out of the traffic's way (the retry's
/// yield variant, retry.yield_hold_s): of the candidates that pass a rung's checks, the cheapest
/// whose last tracked state, braking straight ahead at brake_fraction x a_max to a stop and then
/// standing, stays collision-free for `seconds` after the plan's end is chosen; the cheapest that
/// passes when none does. Recorded traffic does not react: a follower that never brakes runs into
/// an ego that stops in its lane, however late the plan brakes (CHN_Sha-12: car 314 behind an ego
/// that cannot take the corner ahead), and only a plan that moves aside before stopping avoids it.
struct EndHold {
    double seconds = 0.0;
    double brake_fraction = 0.5;

    friend bool operator==(const EndHold&, const EndHold&) = default;
};

}  // namespace frenetix::planner
