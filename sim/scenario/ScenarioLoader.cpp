// SPDX-License-Identifier: MIT
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <dirent.h>
#include <set>
#include <sstream>

#include "sim/scenario/Scenario.hpp"

namespace sim::scenario {
namespace {

// A validation failure, carried out of the walk as a value-with-location.
struct Invalid {
    std::string message;
};

class Reader {
public:
    explicit Reader(std::string file) : m_file(std::move(file)) {}

    [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& why) const {
        std::ostringstream s;
        s << m_file << ":" << (at.Mark().line + 1) << ": key '" << key << "': " << why;
        throw Invalid{s.str()};
    }
    void onlyKeys(const YAML::Node& map, const std::string& where, std::initializer_list<const char*> allowed) const {
        if (!map.IsMap()) fail(map, where, "must be a mapping");
        const std::set<std::string> ok(allowed.begin(), allowed.end());
        for (const auto& kv : map) {
            const std::string k = kv.first.as<std::string>();
            if (ok.count(k) == 0) fail(kv.first, where.empty() ? k : where + "." + k, "unknown key");
        }
    }
    double number(const YAML::Node& map, const char* key, const std::string& where, double def, double lo, double hi) const {
        const YAML::Node n = map[key];
        if (!n) return def;
        double v = 0;
        try {
            v = n.as<double>();
        } catch (const YAML::Exception&) {
            fail(n, path(where, key), "must be a number");
        }
        if (!std::isfinite(v) || v < lo || v > hi) {
            std::ostringstream s;
            s << "value " << v << " out of range [" << lo << ", " << hi << "]";
            fail(n, path(where, key), s.str());
        }
        return v;
    }
    bool boolean(const YAML::Node& map, const char* key, const std::string& where, bool def) const {
        const YAML::Node n = map[key];
        if (!n) return def;
        try {
            return n.as<bool>();
        } catch (const YAML::Exception&) {
            fail(n, path(where, key), "must be true or false");
        }
    }
    std::string text(const YAML::Node& map, const char* key, const std::string& where, const std::string& def) const {
        const YAML::Node n = map[key];
        if (!n) return def;
        if (!n.IsScalar()) fail(n, path(where, key), "must be a string");
        return n.as<std::string>();
    }
    Eigen::Vector3d vec3(const YAML::Node& n, const std::string& key, double limit) const {
        if (!n.IsSequence() || n.size() != 3) fail(n, key, "must be a list of 3 numbers [north, east, down]");
        Eigen::Vector3d v;
        for (int i = 0; i < 3; ++i) {
            try {
                v[i] = n[i].as<double>();
            } catch (const YAML::Exception&) {
                fail(n, key, "must be a list of 3 numbers");
            }
            if (!std::isfinite(v[i]) || std::abs(v[i]) > limit) fail(n, key, "coordinate out of range");
        }
        return v;
    }
    Eigen::Vector3d vec3(const YAML::Node& map, const char* key, const std::string& where, const Eigen::Vector3d& def,
                         double limit = 5000.0) const {
        const YAML::Node n = map[key];
        return n ? vec3(n, path(where, key), limit) : def;
    }
    static std::string path(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }

private:
    std::string m_file;
};

TrajectorySpec readTrajectory(const Reader& r, const YAML::Node& n, const std::string& where) {
    r.onlyKeys(n, where, {"kind", "start_ned_m", "velocity_ned_mps", "points_ned_m", "speed_mps", "loop", "radius_m",
                          "clockwise", "amplitude_m", "period_s", "vertical_m", "closing_speed_mps",
                          "miss_distance_m", "time_to_impact_s", "azimuth_deg", "elevation_deg", "miss_angle_deg"});
    TrajectorySpec t;
    const std::string kind = r.text(n, "kind", where, "");
    using K = TrajectorySpec::Kind;
    if (kind == "constant_velocity") t.kind = K::kConstantVelocity;
    else if (kind == "waypoints") t.kind = K::kWaypoints;
    else if (kind == "orbit") t.kind = K::kOrbit;
    else if (kind == "hover") t.kind = K::kHover;
    else if (kind == "collision") t.kind = K::kCollision;
    else if (kind == "weave") t.kind = K::kWeave;
    else r.fail(n["kind"] ? n["kind"] : n, where + ".kind", "must be one of constant_velocity, waypoints, orbit, hover, collision, weave");
    t.start_ned_m = r.vec3(n, "start_ned_m", where, t.start_ned_m);
    t.velocity_ned_mps = r.vec3(n, "velocity_ned_mps", where, t.velocity_ned_mps, 30.0);
    if (n["points_ned_m"]) {
        const YAML::Node pts = n["points_ned_m"];
        if (!pts.IsSequence() || pts.size() < 2) r.fail(pts, where + ".points_ned_m", "needs at least 2 points");
        for (const auto& p : pts) t.points_ned_m.push_back(r.vec3(p, where + ".points_ned_m", 5000.0));
    } else if (t.kind == K::kWaypoints) {
        r.fail(n, where + ".points_ned_m", "required for waypoints");
    }
    t.speed_mps = r.number(n, "speed_mps", where, t.speed_mps, 0.1, 30.0);
    t.loop = r.boolean(n, "loop", where, t.loop);
    t.radius_m = r.number(n, "radius_m", where, t.radius_m, 1.0, 1000.0);
    t.clockwise = r.boolean(n, "clockwise", where, t.clockwise);
    t.amplitude_m = r.number(n, "amplitude_m", where, t.amplitude_m, 0.0, 50.0);
    t.period_s = r.number(n, "period_s", where, t.period_s, 0.5, 120.0);
    t.vertical_m = r.number(n, "vertical_m", where, t.vertical_m, 0.0, 50.0);
    t.closing_speed_mps = r.number(n, "closing_speed_mps", where, t.closing_speed_mps, 0.5, 40.0);
    t.miss_distance_m = r.number(n, "miss_distance_m", where, t.miss_distance_m, 0.0, 50.0);
    t.time_to_impact_s = r.number(n, "time_to_impact_s", where, t.time_to_impact_s, 1.0, 300.0);
    t.azimuth_deg = r.number(n, "azimuth_deg", where, t.azimuth_deg, -180.0, 180.0);
    t.elevation_deg = r.number(n, "elevation_deg", where, t.elevation_deg, -60.0, 60.0);
    t.miss_angle_deg = r.number(n, "miss_angle_deg", where, t.miss_angle_deg, -180.0, 180.0);
    return t;
}

double spanFromSize(const Reader& r, const YAML::Node& n, const std::string& where) {
    const std::string size = r.text(n, "size", where, "medium");
    if (size == "small") return 0.25;
    if (size == "medium") return 0.35;
    if (size == "large") return 0.6;
    r.fail(n["size"], where + ".size", "must be small (0.25 m), medium (0.35 m) or large (0.6 m)");
}

void readBody(const Reader& r, const YAML::Node& root, Scenario& s) {
    r.onlyKeys(root, "", {"name", "description", "duration_s", "seed", "has_net", "net_release_s", "net_attach_s", "ally", "wind",
                          "enemies", "birds", "detector", "expect"});
    s.name = r.text(root, "name", "", "");
    if (s.name.empty() || s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos)
        r.fail(root["name"] ? root["name"] : root, "name", "required: lower-case letters, digits, '_' or '-'");
    s.description = r.text(root, "description", "", "");
    s.duration_s = r.number(root, "duration_s", "", s.duration_s, 1.0, 600.0);
    s.seed = static_cast<uint32_t>(r.number(root, "seed", "", 1, 0, 4294967295.0));
    s.has_net = r.boolean(root, "has_net", "", false);
    if (root["net_release_s"]) {
        s.net_release_s = r.number(root, "net_release_s", "", 0, 0.0, s.duration_s);
        if (!s.has_net) r.fail(root["net_release_s"], "net_release_s", "needs has_net: true");
    }
    if (root["net_attach_s"]) {
        s.net_attach_s = r.number(root, "net_attach_s", "", 0, 0.0, s.duration_s);
        if (s.has_net) r.fail(root["net_attach_s"], "net_attach_s", "needs has_net: false (the net comes later)");
    }
    if (!root["ally"]) r.fail(root, "ally", "required");
    const YAML::Node ally = root["ally"];
    r.onlyKeys(ally, "ally", {"start_ned_m", "yaw_deg", "cruise_speed_mps", "camera_pitch_deg", "mission"});
    s.ally_start_ned_m = r.vec3(ally, "start_ned_m", "ally", s.ally_start_ned_m);
    if (s.ally_start_ned_m.z() > -1.0) r.fail(ally["start_ned_m"], "ally.start_ned_m", "the ally starts airborne (down < -1 m)");
    s.ally_yaw_deg = r.number(ally, "yaw_deg", "ally", 0.0, -180.0, 360.0);
    s.cruise_speed_mps = r.number(ally, "cruise_speed_mps", "ally", 5.0, 0.5, 12.0);
    s.camera_pitch_deg = r.number(ally, "camera_pitch_deg", "ally", 0.0, -45.0, 45.0);
    const YAML::Node mission = ally["mission"];
    if (!mission || !mission.IsSequence() || mission.size() == 0) r.fail(mission ? mission : ally, "ally.mission", "needs at least one waypoint");
    for (const auto& wp : mission) {
        s.mission_ned_m.push_back(r.vec3(wp, "ally.mission", 5000.0));
        if (s.mission_ned_m.back().z() > -1.0) r.fail(wp, "ally.mission", "waypoints must be airborne (down < -1 m)");
    }
    if (const YAML::Node wind = root["wind"]) {
        r.onlyKeys(wind, "wind", {"gust_sigma_mps"});
        s.gust_sigma_mps = r.number(wind, "gust_sigma_mps", "wind", 0.0, 0.0, 5.0);
    }
}

void readWorld(const Reader& r, const YAML::Node& root, Scenario& s) {
    if (const YAML::Node enemies = root["enemies"]) {
        if (!enemies.IsSequence()) r.fail(enemies, "enemies", "must be a list");
        int i = 0;
        for (const auto& e : enemies) {
            const std::string where = "enemies[" + std::to_string(i++) + "]";
            r.onlyKeys(e, where, {"size", "start_s", "end_s", "trajectory"});
            EnemySpec spec;
            spec.span_m = spanFromSize(r, e, where);
            spec.start_s = r.number(e, "start_s", where, 0.0, 0.0, s.duration_s);
            spec.end_s = r.number(e, "end_s", where, 1e9, spec.start_s, 1e9);
            if (!e["trajectory"]) r.fail(e, where + ".trajectory", "required");
            spec.trajectory = readTrajectory(r, e["trajectory"], where + ".trajectory");
            s.enemies.push_back(spec);
        }
    }
    if (const YAML::Node birds = root["birds"]) {
        r.onlyKeys(birds, "birds", {"count", "centre_ned_m", "radius_m"});
        s.bird_count = static_cast<int>(r.number(birds, "count", "birds", 0, 0, 50));
        s.bird_centre_ned_m = r.vec3(birds, "centre_ned_m", "birds", s.bird_centre_ned_m);
        s.bird_radius_m = r.number(birds, "radius_m", "birds", s.bird_radius_m, 5.0, 1000.0);
    }
    if (const YAML::Node d = root["detector"]) {
        r.onlyKeys(d, "detector", {"box_jitter_px", "miss_rate", "false_positives_per_frame", "latency_ms", "max_range_m", "score"});
        OracleSpec& o = s.oracle;
        o.box_jitter_px = r.number(d, "box_jitter_px", "detector", o.box_jitter_px, 0.0, 20.0);
        o.miss_rate = r.number(d, "miss_rate", "detector", o.miss_rate, 0.0, 0.9);
        o.false_positives_per_frame = r.number(d, "false_positives_per_frame", "detector", o.false_positives_per_frame, 0.0, 2.0);
        o.latency_ms = r.number(d, "latency_ms", "detector", o.latency_ms, 0.0, 500.0);
        o.max_range_m = r.number(d, "max_range_m", "detector", o.max_range_m, 1.0, 200.0);
        o.score = r.number(d, "score", "detector", o.score, 0.05, 1.0);
    }
    if (const YAML::Node x = root["expect"]) {
        r.onlyKeys(x, "expect", {"min_separation_m", "collided", "captured", "capture_within_s", "max_offboard_entries",
                                 "return_to_mission_within_s", "no_offboard"});
        Expectations& e = s.expect;
        if (x["min_separation_m"]) e.min_separation_m = r.number(x, "min_separation_m", "expect", 0, 0.0, 100.0);
        if (x["collided"]) e.collided = r.boolean(x, "collided", "expect", false);
        if (x["captured"]) e.captured = r.boolean(x, "captured", "expect", false);
        if (x["capture_within_s"]) e.capture_within_s = r.number(x, "capture_within_s", "expect", 0, 0.0, 600.0);
        if (x["max_offboard_entries"]) e.max_offboard_entries = static_cast<int>(r.number(x, "max_offboard_entries", "expect", 0, 0, 100));
        if (x["return_to_mission_within_s"]) e.return_to_mission_within_s = r.number(x, "return_to_mission_within_s", "expect", 0, 0.0, 600.0);
        if (x["no_offboard"]) e.no_offboard = r.boolean(x, "no_offboard", "expect", false);
    }
}

}  // namespace

bool loadScenario(const std::string& path, Scenario& out, std::string& error) {
    Scenario s;
    s.file = path;
    try {
        const YAML::Node root = YAML::LoadFile(path);
        const Reader r(path);
        if (!root.IsMap()) r.fail(root, "(top)", "a scenario file is a mapping");
        readBody(r, root, s);
        readWorld(r, root, s);
    } catch (const Invalid& e) {
        error = e.message;
        return false;
    } catch (const YAML::BadFile&) {
        error = path + ": cannot read the file";
        return false;
    } catch (const YAML::ParserException& e) {
        error = path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax: " + e.msg;
        return false;
    } catch (const YAML::Exception& e) {
        error = path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg;
        return false;
    }
    out = std::move(s);
    return true;
}

std::vector<std::string> listScenarioFiles(const std::string& dir) {
    std::vector<std::string> files;
    if (DIR* d = opendir(dir.c_str())) {
        while (const dirent* e = readdir(d)) {
            const std::string n = e->d_name;
            if (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0) files.push_back(dir + "/" + n);
        }
        closedir(d);
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace sim::scenario
