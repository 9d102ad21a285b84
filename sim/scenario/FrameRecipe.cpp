// SPDX-License-Identifier: MIT
#include "sim/scenario/FrameRecipe.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "sim/render/YoloLabel.hpp"
#include "sim/scenario/CameraFeed.hpp"
#include "sim/scenario/Folders.hpp"
#include "sim/scenario/Scenario.hpp"
#include "sim/scenario/WorldBuilder.hpp"

namespace sim::scenario {
namespace {

constexpr int kFrameWidth_px = 640, kFrameHeight_px = 480;  // the simulator's camera frames
constexpr int kJpegQuality = 92;                            // as the dataset dump's

void put(std::string& s, float v) {
    char b[24];
    std::snprintf(b, sizeof b, " %.9g", static_cast<double>(v));  // 9 digits: the same float back
    s += b;
}

bool readFloat(std::istringstream& in, float& v) {
    std::string tok;
    if (!(in >> tok)) return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtof(tok.c_str(), &end);
    return errno == 0 && *end == '\0' && std::isfinite(v);
}

bool readUnsigned(std::istringstream& in, unsigned long long max, unsigned long long& v) {
    std::string tok;
    if (!(in >> tok) || tok.empty() || tok[0] == '-') return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtoull(tok.c_str(), &end, 10);
    return errno == 0 && *end == '\0' && v <= max;
}

// A scenario's world and its run's look, kept while consecutive recipes share them.
struct Loaded {
    std::string scenario_file;
    uint32_t seed = 0;
    world::World world;
    std::unique_ptr<CameraFeed> feed;
};

}  // namespace

std::string formatRecipe(const FrameRecipe& r) {
    std::string s = r.scenario_file + " " + std::to_string(r.seed) + " " + std::to_string(r.t_us);
    for (int i = 0; i < 3; ++i) put(s, r.pose.p_ned[i]);
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) put(s, r.pose.r_cam_to_ned(i, j));
    }
    for (int i = 0; i < 3; ++i) put(s, r.pose.w_cam_radps[i]);
    s += ' ';
    if (r.active.empty()) s += '-';
    for (bool a : r.active) s += a ? '1' : '0';
    put(s, r.view_x0_px);
    put(s, r.view_y0_px);
    put(s, r.view_x1_px);
    put(s, r.view_y1_px);
    return s;
}

bool parseRecipe(const std::string& line, FrameRecipe& out, std::string& error) {
    std::istringstream in(line);
    FrameRecipe r;
    unsigned long long seed = 0, t_us = 0;
    if (!(in >> r.scenario_file)) return error = "no scenario file", false;
    if (!readUnsigned(in, 0xffffffffull, seed)) return error = "bad seed", false;
    if (!readUnsigned(in, 1ull << 40, t_us)) return error = "bad time (microseconds)", false;
    r.seed = static_cast<uint32_t>(seed);
    r.t_us = t_us;
    for (int i = 0; i < 3; ++i) {
        if (!readFloat(in, r.pose.p_ned[i])) return error = "bad camera position", false;
    }
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            if (!readFloat(in, r.pose.r_cam_to_ned(i, j))) return error = "bad camera rotation", false;
        }
    }
    // A rotation, or the render is of no camera: columns of unit length, at right angles.
    const Eigen::Matrix3f gram = r.pose.r_cam_to_ned.transpose() * r.pose.r_cam_to_ned;
    if (!gram.isApprox(Eigen::Matrix3f::Identity(), 1e-3f)) return error = "camera rotation is not a rotation", false;
    for (int i = 0; i < 3; ++i) {
        if (!readFloat(in, r.pose.w_cam_radps[i])) return error = "bad camera rate", false;
    }
    std::string mask;
    if (!(in >> mask)) return error = "no enemy mask", false;
    if (mask != "-") {
        for (char c : mask) {
            if (c != '0' && c != '1') return error = "bad enemy mask (0 and 1 per enemy, or -)", false;
            r.active.push_back(c == '1');
        }
    }
    float* view[] = {&r.view_x0_px, &r.view_y0_px, &r.view_x1_px, &r.view_y1_px};
    for (float* v : view) {
        if (!readFloat(in, *v)) return error = "bad view", false;
    }
    if (!(r.view_x0_px >= 0 && r.view_y0_px >= 0 && r.view_x1_px <= kFrameWidth_px && r.view_y1_px <= kFrameHeight_px &&
          r.view_x1_px - r.view_x0_px >= 16 && r.view_y1_px - r.view_y0_px >= 16)) {
        return error = "view outside the 640x480 frame or under 16 px", false;
    }
    std::string extra;
    if (in >> extra) return error = "unexpected '" + extra + "' after the view", false;
    out = r;
    return true;
}

void MinedFrames::onCameraFrame(uint32_t sequence, const FrameRecipe& r) {
    m_recent.emplace_back(sequence, r);
    if (m_recent.size() > 16) m_recent.pop_front();  // as VisionScore remembers them
}

void MinedFrames::onMined(Kind kind, uint32_t sequence, float x0_px, float y0_px, float x1_px, float y1_px) {
    const auto it = std::find_if(m_recent.begin(), m_recent.end(), [&](const auto& f) { return f.first == sequence; });
    if (it == m_recent.end()) return;
    std::vector<FrameRecipe>& frames = m_frames[static_cast<size_t>(kind)];
    if (!frames.empty() && it->second.t_us < frames.back().t_us + kSpacing_us) return;
    FrameRecipe r = it->second;
    r.view_x0_px = x0_px, r.view_y0_px = y0_px, r.view_x1_px = x1_px, r.view_y1_px = y1_px;
    frames.push_back(r);
}

RenderFramesSummary renderFrames(const std::string& list_path, const std::string& out_dir) {
    RenderFramesSummary sum;
    std::ifstream list(list_path);
    if (!list) return sum.error = "cannot read " + list_path, sum;
    if (!makeFolders(out_dir + "/images") || !makeFolders(out_dir + "/labels")) {
        return sum.error = "cannot create " + out_dir + "/images and /labels", sum;
    }
    const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, kJpegQuality};
    Loaded at;
    world::World seen;
    std::vector<std::string> names;
    std::string line;
    for (int line_no = 1; std::getline(list, line); ++line_no) {
        const std::string where = list_path + ":" + std::to_string(line_no) + ": ";
        if (line.empty() || line[0] == '#') continue;
        FrameRecipe r;
        std::string why;
        if (!parseRecipe(line, r, why)) return sum.error = where + why, sum;
        if (!at.feed || r.scenario_file != at.scenario_file || r.seed != at.seed) {
            Scenario sc;
            if (!loadScenario(r.scenario_file, sc, why)) return sum.error = where + why, sum;
            at.world = buildWorld(sc);
            at.feed = std::make_unique<CameraFeed>(kFrameWidth_px, kFrameHeight_px, r.seed);
            at.scenario_file = r.scenario_file;
            at.seed = r.seed;
        }
        if (r.active.size() != at.world.enemies.size()) {
            return sum.error = where + "the enemy mask has " + std::to_string(r.active.size()) + " entries; " +
                               r.scenario_file + " has " + std::to_string(at.world.enemies.size()) + " enemies",
                   sum;
        }
        world::activeWorld(at.world, r.active, seen);
        // The run's own time arithmetic (Simulation: t = t_us * 1e-6), so the same pixels.
        at.feed->render(r.pose, seen, static_cast<double>(r.t_us) * 1e-6);
        const cv::Rect view(static_cast<int>(std::lround(r.view_x0_px)), static_cast<int>(std::lround(r.view_y0_px)),
                            static_cast<int>(std::lround(r.view_x1_px - r.view_x0_px)),
                            static_cast<int>(std::lround(r.view_y1_px - r.view_y0_px)));
        const cv::Rect cut = view & cv::Rect(0, 0, kFrameWidth_px, kFrameHeight_px);
        const render::CameraModel crop_cam = render::CameraModel::piCameraV2(cut.width, cut.height);
        std::vector<std::string> labels;
        for (render::GroundTruth g : at.feed->lastTruth()) {
            // The box as the detector's region shows it: clipped to the view, in its pixels.
            const float x0 = std::max(g.x_px, static_cast<float>(cut.x));
            const float y0 = std::max(g.y_px, static_cast<float>(cut.y));
            const float x1 = std::min(g.x_px + g.w_px, static_cast<float>(cut.x + cut.width));
            const float y1 = std::min(g.y_px + g.h_px, static_cast<float>(cut.y + cut.height));
            g.x_px = x0 - static_cast<float>(cut.x), g.y_px = y0 - static_cast<float>(cut.y);
            g.w_px = x1 - x0, g.h_px = y1 - y0;
            g.visible = g.visible && g.w_px > 0.0f && g.h_px > 0.0f;
            const int cls = render::yoloClass(g);
            const std::string label = render::yoloLine(g, crop_cam, cls);
            if (label.empty()) continue;
            labels.push_back(label);
            ++(cls == render::kYoloBirdClass ? sum.bird_boxes : sum.drone_boxes);
        }
        char name[32];
        std::snprintf(name, sizeof name, "%06u", static_cast<unsigned>(sum.images));
        const std::string image = out_dir + "/images/" + name + ".jpg";
        if (!cv::imwrite(image, at.feed->lastBgr()(cut), jpeg)) return sum.error = "cannot write " + image, sum;
        if (!writeLines(out_dir + "/labels/" + name + ".txt", labels)) {
            return sum.error = std::string("cannot write the label of ") + name, sum;
        }
        names.push_back("images/" + std::string(name) + ".jpg");
        ++sum.images;
    }
    if (!writeLines(out_dir + "/train.txt", names)) return sum.error = "cannot write " + out_dir + "/train.txt", sum;
    sum.ok = true;
    return sum;
}

}  // namespace sim::scenario
