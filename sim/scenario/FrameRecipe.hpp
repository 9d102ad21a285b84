// SPDX-License-Identifier: MIT
#pragma once
// A camera frame of a scenario run written down as what it takes to render it again: the
// scenario, the seed (the run's randomised look), the time, the camera pose, which enemies were
// drawn and the region the firmware's detector ran on. The renderer is deterministic, so a
// recipe gives the same pixels the firmware saw without flying the run again, and a list of
// recipes a few hundred kilobytes long stands for a folder of images.
//
// Used to mine the frames where the firmware's detector put a box on nothing or missed a drone
// (DIR/false_alarms.txt and DIR/missed.txt of every --detector vision run) and to render them
// as training data or to look at (kestrel-sim --render-frames LIST --out DIR).
#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "sim/world/Frames.hpp"

namespace sim::scenario {

struct FrameRecipe {
    std::string scenario_file;  // as kestrel-sim was given it (a path from the repository root)
    uint32_t seed = 1;
    uint64_t t_us = 0;
    world::CameraPose pose;
    std::vector<bool> active;  // per enemy of the scenario: drawn in this frame
    // The region the detector ran on, in 640x480 frame pixels: the whole frame or a window.
    float view_x0_px = 0, view_y0_px = 0, view_x1_px = 640, view_y1_px = 480;
};

// One line, space separated, every float with the digits that give back the same float.
std::string formatRecipe(const FrameRecipe& r);
// The inverse of formatRecipe; false with the reason when the line is not one.
bool parseRecipe(const std::string& line, FrameRecipe& out, std::string& error);

// The recipes of a run's frames with a box on nothing and of those with a drone missed:
// remembers the recent camera frames by sequence (a result names the frame it ran on, which is
// older than the newest) and keeps, of each kind, at most one frame per kSpacing_us, since the
// frames of one false alarm or one miss are near copies of each other.
class MinedFrames {
public:
    enum class Kind : uint8_t { kFalseAlarm, kMissed };
    static constexpr uint64_t kSpacing_us = 500000;

    void onCameraFrame(uint32_t sequence, const FrameRecipe& r);
    // The result on frame `sequence` is of this kind, the detector running on that region.
    void onMined(Kind kind, uint32_t sequence, float x0_px, float y0_px, float x1_px, float y1_px);
    const std::vector<FrameRecipe>& frames(Kind kind) const { return m_frames[static_cast<size_t>(kind)]; }

private:
    std::deque<std::pair<uint32_t, FrameRecipe>> m_recent;
    std::array<std::vector<FrameRecipe>, 2> m_frames;
};

struct RenderFramesSummary {
    uint32_t images = 0;
    uint32_t drone_boxes = 0;
    uint32_t bird_boxes = 0;
    bool ok = false;
    std::string error;  // names the list's line or the file that failed
};

// Renders every recipe of the list at `list_path` (blank lines and lines starting with # are
// skipped) into out_dir/images/NNNNNN.jpg, cut to the recipe's view, with YOLO labels (drone 0,
// bird 1) of what the renderer drew inside that view in out_dir/labels/NNNNNN.txt, and lists
// them all in out_dir/train.txt: they are training frames only.
RenderFramesSummary renderFrames(const std::string& list_path, const std::string& out_dir);

}  // namespace sim::scenario
