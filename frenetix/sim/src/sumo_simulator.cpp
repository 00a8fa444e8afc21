#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <fcntl.h>
#include <libsumo/libtraci.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <frenetix/common/angle.hpp>
#include <frenetix/common/oriented_box.hpp>
#include <frenetix/common/spawn.hpp>
#include <frenetix/sim/sumo_simulator.hpp>

namespace frenetix::sim {

namespace {

const char* const kEgo = "ego";

/// Blocks SIGPIPE for the calling thread while TraCI talks to SUMO and discards one raised
/// meanwhile (a write to a connection SUMO has closed): the failure then surfaces as the TraCI
/// call's error. Neither the process's signal disposition nor other threads' masks change, as
/// befits a library.
class SigpipeBlock {
  public:
    SigpipeBlock() {
        sigemptyset(&pipe_);
        sigaddset(&pipe_, SIGPIPE);
        pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
    }
    ~SigpipeBlock() {
        if (!sigismember(&old_, SIGPIPE)) {
            sigset_t pending;
            sigpending(&pending);
            if (sigismember(&pending, SIGPIPE)) {
                const timespec zero{0, 0};
                (void)sigtimedwait(&pipe_, nullptr, &zero);
            }
        }
        pthread_sigmask(SIG_SETMASK, &old_, nullptr);
    }
    SigpipeBlock(const SigpipeBlock&) = delete;
    SigpipeBlock& operator=(const SigpipeBlock&) = delete;

  private:
    sigset_t pipe_{}, old_{};
};

/// The environment SUMO starts with: ours, plus SUMO_HOME where it is unset (SUMO validates its
/// XML against schemas under SUMO_HOME and otherwise fetches them from the web, failing
/// offline).
std::vector<std::string> sumo_environment() {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e)
        env.emplace_back(*e);
    if (std::getenv("SUMO_HOME") == nullptr)
        env.emplace_back("SUMO_HOME=/usr/share/sumo");
    return env;
}

std::string last_line(const std::filesystem::path& log) {
    if (log.empty())
        return {};
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line)) {
        if (line.find("rror") != std::string::npos || last.empty())
            last = line;
    }
    return last;
}

bool log_contains(const std::filesystem::path& log, const std::string& text) {
    std::ifstream in(log);
    std::string line;
    while (std::getline(in, line)) {
        if (line.find(text) != std::string::npos)
            return true;
    }
    return false;
}

/// Whether process `pid` owns a TCP socket listening on `port` (/proc/net/tcp{,6} entries in
/// state LISTEN, matched by inode against the process's descriptors). SUMO announces its server
/// before it binds, and another program may hold the port: connecting to anything but SUMO's own
/// listener would hang in the TraCI handshake.
bool listens(pid_t pid, int port) {
    std::vector<std::string> inodes;
    char hex_port[8];
    std::snprintf(hex_port, sizeof hex_port, "%04X", port);
    for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
        std::ifstream in(table);
        std::string line;
        std::getline(in, line);  // header
        while (std::getline(in, line)) {
            std::istringstream row(line);
            std::string sl, local, remote, state, queues, timer, retr, uid, timeout, inode;
            row >> sl >> local >> remote >> state >> queues >> timer >> retr >> uid >> timeout >>
                inode;
            const auto colon = local.rfind(':');
            if (state == "0A" && colon != std::string::npos && local.substr(colon + 1) == hex_port)
                inodes.push_back(inode);
        }
    }
    if (inodes.empty())
        return false;
    std::error_code ec;
    const std::filesystem::path fds = "/proc/" + std::to_string(pid) + "/fd";
    // Non-throwing iteration: SUMO may end while its descriptors are listed.
    for (std::filesystem::directory_iterator it(fds, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code link_ec;  // a descriptor closed meanwhile: skip it, keep listing
        const auto target = std::filesystem::read_symlink(it->path(), link_ec).string();
        for (const auto& inode : inodes) {
            if (target == "socket:[" + inode + "]")
                return true;
        }
    }
    return false;
}

bool exited(pid_t pid, int& status) {
    return pid > 0 && ::waitpid(pid, &status, WNOHANG) == pid;
}

std::string describe_exit(int status) {
    if (WIFEXITED(status))
        return "exit code " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status))
        return "signal " + std::to_string(WTERMSIG(status));
    return "status " + std::to_string(status);
}

}  // namespace

Vec2 sumo_front_to_centre(Vec2 front, double theta, double length) {
    return {front.x - 0.5 * length * std::cos(theta), front.y - 0.5 * length * std::sin(theta)};
}
Vec2 centre_to_sumo_front(Vec2 centre, double theta, double length) {
    return {centre.x + 0.5 * length * std::cos(theta), centre.y + 0.5 * length * std::sin(theta)};
}
double sumo_angle_to_theta(double degrees) {
    double t = (90.0 - degrees) * kPi / 180.0;
    t = std::remainder(t, 2.0 * kPi);  // (-pi, pi]
    return t <= -kPi ? t + 2.0 * kPi : t;
}
double theta_to_sumo_angle(double theta) {
    return 90.0 - theta * 180.0 / kPi;
}

int SumoSimulator::free_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0)
        throw SimulationError(std::string("socket: ") + std::strerror(errno));
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
        ::close(fd);
        throw SimulationError(std::string("no free port: ") + std::strerror(errno));
    }
    const int port = ntohs(a.sin_port);
    ::close(fd);
    return port;
}

namespace {

/// SUMO's command line: the configuration, the TraCI port, the seed and step length, and
/// --verbose, which prints "Starting server on port N" (what connect() waits for).
std::vector<std::string> sumo_arguments(const SumoOptions& o, int port) {
    const std::string binary = !o.binary.empty() ? o.binary : (o.gui ? "sumo-gui" : "sumo");
    std::vector<std::string> args = {binary,
                                     "-c",
                                     o.config.string(),
                                     "--remote-port",
                                     std::to_string(port),
                                     "--seed",
                                     std::to_string(o.seed),
                                     "--step-length",
                                     std::to_string(o.dt),
                                     "--no-step-log",
                                     "true",
                                     "--verbose",
                                     "true"};
    if (o.gui) {
        args.insert(args.end(), {"--start", "--quit-on-end"});
    }
    return args;
}

}  // namespace

SumoSimulator::SumoSimulator(const SumoOptions& o) : options_(o) {
    if (!std::filesystem::exists(o.config))
        throw SimulationError(o.config.string() + ": SUMO configuration not found");
    // A connection SUMO has closed must fail the next TraCI call, not kill us with SIGPIPE.
    const SigpipeBlock block;
    const bool user_log = !o.log.empty();
    for (int attempt = 1;; ++attempt) {
        port_ = o.port > 0 ? o.port : o.choose_port ? o.choose_port() : free_port();
        start();
        try {
            connect();
            break;
        } catch (const SimulationError&) {
            // The port was free when chosen, but another process (a second co-simulation of a
            // batch) bound it before SUMO could: a fresh one.
            if (o.port > 0 || attempt == 5 || !log_contains(options_.log, "Address already in use"))
                throw;
            if (!user_log) {
                std::filesystem::remove(options_.log);
                options_.log.clear();
                temp_log_ = false;
            }
        }
    }
    presimulate();
}

void SumoSimulator::start() {
    // SUMO's output always goes to a file: the connection is attempted only once SUMO has said
    // that its server listens (another program may hold the port, and connecting to it would
    // hang), and its last error line explains a failure.
    if (options_.log.empty()) {
        options_.log =
            std::filesystem::temp_directory_path() /
            ("frenetix-sumo-" + std::to_string(::getpid()) + "-" + std::to_string(port_) + ".log");
        temp_log_ = true;
    }
    const int log_fd = ::open(options_.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0)
        throw SimulationError(options_.log.string() + ": " + std::strerror(errno));
    SpawnRequest spawn;
    spawn.argv = sumo_arguments(options_, port_);
    spawn.search_path = true;
    spawn.environment = sumo_environment();
    spawn.stdout_fd = spawn.stderr_fd = log_fd;
    // SUMO waits for its client until one connects: if we are killed before (or while) talking
    // to it, the kernel ends it too.
    spawn.die_with_parent = true;
    try {
        pid_ = spawn_process(spawn);
    } catch (const SpawnError& e) {  // e.g. no such binary
        ::close(log_fd);
        throw SimulationError(e.what());
    }
    ::close(log_fd);
}

void SumoSimulator::connect() {
    // Connect once SUMO reports its server (single attempts every 50 ms after that), watching
    // whether SUMO is still alive: a malformed network or a port in use end the process within a
    // second.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    const std::string listening = "Starting server on port " + std::to_string(port_);
    for (;;) {
        int status = 0;
        if (exited(pid_, status)) {
            pid_ = -1;
            const std::string why = last_line(options_.log);
            const auto args = sumo_arguments(options_, port_);
            throw SimulationError("SUMO (" + args.front() + " -c " + options_.config.string() +
                                  ") exited (" + describe_exit(status) +
                                  ") before accepting a connection on port " +
                                  std::to_string(port_) + (why.empty() ? "" : ": " + why));
        }
        if (std::chrono::steady_clock::now() > deadline) {
            shutdown();
            throw SimulationError("SUMO did not accept a connection on port " +
                                  std::to_string(port_) + " within 60 s");
        }
        if (log_contains(options_.log, listening) && listens(pid_, port_)) {
            try {
                libtraci::Simulation::init(port_, 0, "localhost",
                                           "frenetix-" + std::to_string(port_));
                connected_ = true;
                return;
            } catch (const std::exception&) {
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
}

void SumoSimulator::presimulate() {
    try {
        for (int k = 0; k < options_.presimulation_steps; ++k)
            libtraci::Simulation::step();
        for (const auto& id : libtraci::Vehicle::getIDList()) {
            libtraci::Vehicle::subscribe(
                id, {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_SPEED,
                     libsumo::VAR_LENGTH, libsumo::VAR_WIDTH, libsumo::VAR_VEHICLECLASS});
            subscribed_[id] = true;
        }
    } catch (const std::exception& e) {
        fail("presimulation", &e);
    }
}

SumoSimulator::~SumoSimulator() {
    shutdown();
    if (temp_log_) {
        std::error_code ec;
        std::filesystem::remove(options_.log, ec);
    }
}

void SumoSimulator::shutdown() noexcept {
    const SigpipeBlock block;
    if (connected_) {
        try {
            libtraci::Simulation::close();
        } catch (...) {
        }
        connected_ = false;
    }
    if (pid_ <= 0)
        return;
    int status = 0;
    for (int i = 0; i < 40; ++i) {  // SUMO exits by itself after the client's close
        if (exited(pid_, status)) {
            pid_ = -1;
            return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    ::kill(-pid_, SIGTERM);
    for (int i = 0; i < 40; ++i) {
        if (exited(pid_, status)) {
            pid_ = -1;
            return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
}

void SumoSimulator::fail(const std::string& what, const std::exception* cause) {
    int status = 0;
    std::string msg = "SUMO " + what + " failed";
    // A broken connection usually means SUMO died: give the process a moment to be reaped.
    bool gone = false;
    for (int i = 0; i < 20 && !(gone = exited(pid_, status)); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
    if (gone) {
        pid_ = -1;
        connected_ = false;
        msg += ": SUMO exited mid-run (" + describe_exit(status) + ")";
        const std::string why = last_line(options_.log);
        if (!why.empty())
            msg += ": " + why;
    } else if (cause != nullptr) {
        msg += std::string(": ") + cause->what();
    }
    shutdown();
    throw SimulationError(msg);
}

void SumoSimulator::insert_ego(const EgoPose& pose, double length, double width) {
    const SigpipeBlock block;
    ego_length_ = length;
    try {
        std::string edge;
        for (const auto& e : libtraci::Edge::getIDList()) {
            if (!e.empty() && e[0] != ':') {
                edge = e;
                break;
            }
        }
        if (edge.empty())
            throw SimulationError("SUMO ego insertion failed: the network has no edge");
        const auto ids = libtraci::Vehicle::getIDList();
        const auto pending = libtraci::Simulation::getPendingVehicles();
        if (std::find(ids.begin(), ids.end(), kEgo) != ids.end() ||
            std::find(pending.begin(), pending.end(), kEgo) != pending.end()) {
            throw SimulationError(
                "SUMO ego insertion failed: the traffic already has a vehicle called 'ego'");
        }
        // The scenario's ego was one of SUMO's vehicles when the scenario was made: whatever
        // vehicle now overlaps the ego's start (boxes grown by 1 m) is that twin, and leaves.
        const OrientedBox ego_box(pose.center, pose.theta, length + 1.0, width + 1.0);
        for (const auto& v : vehicles()) {
            if (ego_box.overlaps(OrientedBox(v.center, v.theta, v.length + 1.0, v.width + 1.0))) {
                libtraci::Vehicle::unsubscribe(v.id);
                libtraci::Vehicle::remove(v.id);
                removed_.push_back(v.id);
            }
        }
        libtraci::Route::add("frenetix_ego_route", {edge});
        libtraci::VehicleType::copy("DEFAULT_VEHTYPE", "frenetix_ego_type");
        libtraci::VehicleType::setLength("frenetix_ego_type", length);
        libtraci::VehicleType::setWidth("frenetix_ego_type", width);
        libtraci::Vehicle::add(kEgo, "frenetix_ego_route", "frenetix_ego_type", "now", "best",
                               "base", "0");
        libtraci::Vehicle::setSpeedMode(kEgo, 0);
        libtraci::Vehicle::setLaneChangeMode(kEgo, 0);
    } catch (const SimulationError&) {
        shutdown();
        throw;
    } catch (const std::exception& e) {
        fail("ego insertion", &e);
    }
    move_ego(pose);
}

void SumoSimulator::move_ego(const EgoPose& pose) {
    const SigpipeBlock block;
    const Vec2 front = centre_to_sumo_front(pose.center, pose.theta, ego_length_);
    try {
        libtraci::Vehicle::moveToXY(kEgo, "", -1, front.x, front.y, theta_to_sumo_angle(pose.theta),
                                    2);
        libtraci::Vehicle::setSpeed(kEgo, std::max(0.0, pose.v));
    } catch (const std::exception& e) {
        fail("ego move", &e);
    }
}

void SumoSimulator::subscribe_new() {
    for (const auto& id : libtraci::Simulation::getDepartedIDList()) {
        if (id == kEgo || subscribed_.contains(id))
            continue;
        libtraci::Vehicle::subscribe(
            id, {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_SPEED, libsumo::VAR_LENGTH,
                 libsumo::VAR_WIDTH, libsumo::VAR_VEHICLECLASS});
        subscribed_[id] = true;
    }
}

void SumoSimulator::step() {
    const SigpipeBlock block;
    try {
        libtraci::Simulation::step();
        subscribe_new();
    } catch (const std::exception& e) {
        fail("step", &e);
    }
}

std::vector<VehicleState> SumoSimulator::vehicles() {
    const SigpipeBlock block;
    std::vector<VehicleState> out;
    libsumo::SubscriptionResults all;
    try {
        all = libtraci::Vehicle::getAllSubscriptionResults();
    } catch (const std::exception& e) {
        fail("subscription read", &e);
    }
    for (const auto& entry : all) {
        const std::string& id = entry.first;
        const auto& vars = entry.second;  // a named reference: lambdas may not capture bindings
        if (id == kEgo || std::find(removed_.begin(), removed_.end(), id) != removed_.end())
            continue;
        auto get = [&](int var) -> const libsumo::TraCIResult* {
            const auto it = vars.find(var);
            return it == vars.end() ? nullptr : it->second.get();
        };
        const auto* pos = dynamic_cast<const libsumo::TraCIPosition*>(get(libsumo::VAR_POSITION));
        const auto* ang = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_ANGLE));
        const auto* spd = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_SPEED));
        const auto* len = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_LENGTH));
        const auto* wid = dynamic_cast<const libsumo::TraCIDouble*>(get(libsumo::VAR_WIDTH));
        const auto* cls = dynamic_cast<const libsumo::TraCIString*>(get(libsumo::VAR_VEHICLECLASS));
        if (!pos || !ang || !spd || !len || !wid)
            continue;  // not on the network this step
        VehicleState v;
        v.id = id;
        v.theta = sumo_angle_to_theta(ang->value);
        v.length = len->value;
        v.width = wid->value;
        v.center = sumo_front_to_centre({pos->x, pos->y}, v.theta, v.length);
        v.v = spd->value;
        v.vehicle_class = cls ? cls->value : "";
        out.push_back(std::move(v));
    }
    return out;
}

}  // namespace frenetix::sim
