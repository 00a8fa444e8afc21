#pragma once

#include <map>
#include <string>
#include <vector>

#include <frenetix/scenario/scenario.hpp>
#include <frenetix/sim/map_network.hpp>
#include <frenetix/sim/net_lanelets.hpp>

namespace frenetix::sim {

/// The lanelets a recorded obstacle drives: per state (initial state first) the lanelet its
/// centre lies in whose direction is within 60 degrees of its heading, preferring the lanelet of
/// the state before and its successors and neighbours; -1 where it is on none.
[[nodiscard]] std::vector<int> lanelets_driven(const scenario::Scenario& s,
                                               const scenario::Obstacle& o);

/// The kinds of dynamic obstacle SUMO drives on lanes (cars, trucks, buses, motorcycles, taxis,
/// priority vehicles); others (bicycles, pedestrians, static obstacles) are replayed.
[[nodiscard]] bool sumo_drives(const scenario::Obstacle& o);

/// Per lanelet the fastest recorded speed of the vehicles SUMO will drive on it (the lanes'
/// speeds must allow it, or SUMO would slow them down or refuse their departure speed).
[[nodiscard]] std::map<int, double> recorded_speeds(const scenario::Scenario& s);

/// One recorded vehicle as SUMO departs it.
struct RecordedDeparture {
    int obstacle = 0;
    /// Its first time step, or the first at which SUMO can insert it as recorded (it starts
    /// inside a junction or at an angle to its lane): the .cr.xml replays it until then.
    int step = 0;
    std::string lane;      ///< the SUMO lane of its front at that step
    double pos = 0.0;      ///< its front along that lane, in the lane's length units
    double lateral = 0.0;  ///< its centre's offset from the lane's centre line, left positive
    double speed = 0.0;
    std::vector<std::string> route;  ///< SUMO edges
    bool standing = false;           ///< never faster than 0.5 m/s: it departs and stops there
    bool repaired = false;           ///< its route had a gap the network's connections closed
};

/// The recorded traffic as SUMO routes.
struct RecordedTraffic {
    std::vector<RecordedDeparture> departures;  ///< by step, then obstacle ID
    /// Obstacles the .cr.xml keeps and the co-simulation replays as recorded: those SUMO does not
    /// drive, the vehicles it cannot place, and those it departs after their first step (kept up
    /// to the step before their departure), each with the reason.
    std::vector<std::pair<int, std::string>> replayed;
    std::string routes_xml;  ///< the .rou.xml: a vType per vehicle, vehicles sorted by departure
};

/// Places every recorded vehicle of `s` on the network netconvert built (`net`, read back) from
/// the planned network `plan`: its route the edges of the lanelets it drives (a gap closed by the
/// shortest path of at most four edges, else the route ends there), its departure at its first
/// step with its front at its recorded front and its recorded speed, its own vType (its length
/// and width, no driver imperfection, its top speed the fastest it was recorded at).
/// `not_before` defers vehicles (by obstacle ID) to that step or later: those SUMO inserted off
/// their recorded state in a replay of an earlier attempt.
[[nodiscard]] RecordedTraffic recorded_traffic(const scenario::Scenario& s, const MapNetwork& plan,
                                               const NetGraph& net,
                                               const std::map<int, int>& not_before = {});

}  // namespace frenetix::sim
