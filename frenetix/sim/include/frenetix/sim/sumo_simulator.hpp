#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <sys/types.h>

#include <frenetix/sim/traffic_simulator.hpp>

namespace frenetix::sim {

struct SumoOptions {
    std::filesystem::path config;  ///< the .sumo.cfg
    int port = 0;                  ///< 0: a free loopback port is chosen
    int seed = 0;
    double dt = 0.1;
    int presimulation_steps = 0;
    bool gui = false;           ///< sumo-gui instead of sumo
    std::string binary;         ///< empty: "sumo" / "sumo-gui" from PATH
    std::filesystem::path log;  ///< SUMO's stdout and stderr go here (empty: /dev/null)
    /// How a port is chosen when `port` is 0 (empty: SumoSimulator::free_port); a test injects
    /// one that is taken.
    std::function<int()> choose_port;
};

/// SUMO in its own process, driven through libtracicpp (TraCI over TCP on the loopback). The
/// constructor starts SUMO, connects (with a port it chose, again on a fresh one when another
/// process took it before SUMO could bind it, at most five times), and runs the presimulation; the
/// destructor closes the connection and makes sure the process is gone (terminated, then killed,
/// and reaped).
class SumoSimulator final : public TrafficSimulator {
  public:
    explicit SumoSimulator(const SumoOptions& options);
    ~SumoSimulator() override;
    SumoSimulator(const SumoSimulator&) = delete;
    SumoSimulator& operator=(const SumoSimulator&) = delete;

    void insert_ego(const EgoPose& pose, double length, double width) override;
    void move_ego(const EgoPose& pose) override;
    void step() override;
    [[nodiscard]] std::vector<VehicleState> vehicles() override;

    [[nodiscard]] pid_t pid() const { return pid_; }
    /// Vehicles removed at the ego's insertion because they overlapped its start.
    [[nodiscard]] const std::vector<std::string>& removed() const { return removed_; }
    [[nodiscard]] int port() const { return port_; }

    /// A TCP port on 127.0.0.1 that was free a moment ago (bind to port 0, read it, close).
    [[nodiscard]] static int free_port();

  private:
    void start();        ///< spawns SUMO, its output into options_.log
    void connect();      ///< TraCI, once SUMO's server listens
    void presimulate();  ///< the configured warm-up steps, then subscriptions
    void subscribe_new();
    [[noreturn]] void fail(const std::string& what, const std::exception* cause);
    void shutdown() noexcept;

    SumoOptions options_;
    pid_t pid_ = -1;
    int port_ = 0;
    bool connected_ = false;
    bool temp_log_ = false;
    double ego_length_ = 5.0;
    std::map<std::string, bool> subscribed_;
    std::vector<std::string> removed_;  ///< vehicles taken out for the ego (its SUMO twin)
};

/// Front bumper (SUMO) <-> box centre (CommonRoad), and SUMO's heading (degrees clockwise from
/// north) <-> CommonRoad's (rad counter-clockwise from +x, normalised to (-pi, pi]).
[[nodiscard]] Vec2 sumo_front_to_centre(Vec2 front, double theta, double length);
[[nodiscard]] Vec2 centre_to_sumo_front(Vec2 centre, double theta, double length);
[[nodiscard]] double sumo_angle_to_theta(double degrees);
[[nodiscard]] double theta_to_sumo_angle(double theta);

}  // namespace frenetix::sim
