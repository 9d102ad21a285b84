// SPDX-License-Identifier: MIT
// The committed default model (models/): its bytes are the ones the manifest's sha256 names and
// the ones embedded in the firmware, and the firmware's detect pipeline reproduces the stored
// golden detections on the committed rendered frames (models/golden/), each of which finds the
// drone its label holds. KESTREL_WRITE_GOLDEN=1 rewrites golden.txt instead (make golden).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "mavlink_gen/Sha256.hpp"
#include "tools/kestrel-detect/Detector.hpp"
#include "vision/DefaultModel.hpp"
#include "vision/SsdDecoder.hpp"

#include "CppUTest/TestHarness.h"

namespace {

const std::string kModels = "models/";
const std::string kBlob = kModels + "kestrel-drone.kmodel";
const std::string kManifest = kModels + "kestrel-drone.manifest.json";
const std::string kGolden = kModels + "golden/golden.txt";
const char* const kFrames[] = {"near_5m", "mid_12m", "far_20m"};

std::string readFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::string sha256Hex(const std::string& bytes) {
    mavlink_gen::Sha256 h;
    h.reset();
    h.update(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    uint8_t d[mavlink_gen::Sha256::kDigestLen];
    h.finish(d);
    std::string hex;
    char two[3];
    for (uint8_t b : d) {
        std::snprintf(two, sizeof two, "%02x", b);
        hex += two;
    }
    return hex;
}

// The manifest's "files" entry for `name`: {"sha256": "...", ...}.
std::string manifestSha(const std::string& json, const std::string& name) {
    const size_t at = json.find("\"" + name + "\"");
    if (at == std::string::npos) return "";
    const size_t key = json.find("\"sha256\": \"", at);
    return key == std::string::npos ? "" : json.substr(key + 11, 64);
}

// The label's box in image pixels.
vision::Box truthOf(const std::string& label, int w, int h) {
    std::ifstream f(label);
    int cls = 0;
    float cx = 0, cy = 0, bw = 0, bh = 0;
    f >> cls >> cx >> cy >> bw >> bh;
    return {(cx - bw / 2) * static_cast<float>(w), (cy - bh / 2) * static_cast<float>(h),
            (cx + bw / 2) * static_cast<float>(w), (cy + bh / 2) * static_cast<float>(h)};
}

float iouWithTruth(const kdetect::Box& a, const vision::Box& truth) {
    return vision::iou(vision::Box{a.x0, a.y0, a.x1, a.y1}, truth);
}

std::vector<kdetect::Box> detectFrame(kdetect::Detector& d, const std::string& frame, cv::Mat& rgb) {
    const cv::Mat bgr = cv::imread(kModels + "golden/" + frame + ".jpg", cv::IMREAD_COLOR);
    CHECK_TEXT(!bgr.empty(), ("cannot read golden frame " + frame).c_str());
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    vision::ImageView view;
    view.data = rgb.data;
    view.width_px = static_cast<uint32_t>(rgb.cols);
    view.height_px = static_cast<uint32_t>(rgb.rows);
    view.stride_bytes = static_cast<uint32_t>(rgb.step);
    view.layout = vision::PixelLayout::kRgb24;
    std::vector<kdetect::Box> out;
    std::string error;
    CHECK_TEXT(d.detect(view, out, error), error.c_str());
    return out;
}

}  // namespace

TEST_GROUP(DefaultModelFiles){};

TEST(DefaultModelFiles, TheBlobsShaIsTheOneTheManifestNames) {
    const std::string blob = readFile(kBlob);
    const std::string manifest = readFile(kManifest);
    CHECK_TEXT(!blob.empty(), ("missing " + kBlob).c_str());
    CHECK_TEXT(!manifest.empty(), ("missing " + kManifest).c_str());
    STRCMP_EQUAL(manifestSha(manifest, "kestrel-drone.kmodel").c_str(), sha256Hex(blob).c_str());
    STRCMP_EQUAL(manifestSha(manifest, "kestrel-drone.onnx").c_str(), sha256Hex(readFile(kModels + "kestrel-drone.onnx")).c_str());
}

TEST(DefaultModelFiles, TheFirmwareEmbedsExactlyTheCommittedBlob) {
    const std::string blob = readFile(kBlob);
    const common::ConstByteSpan embedded = vision::defaultModelBlob();
    UNSIGNED_LONGS_EQUAL(blob.size(), embedded.size());
    CHECK(std::string(reinterpret_cast<const char*>(embedded.data()), embedded.size()) == blob);
}

TEST_GROUP(GoldenFrames){};

TEST(GoldenFrames, ThePipelineReproducesTheStoredDetectionsAndFindsEachDrone) {
    kdetect::Detector d;
    std::string error;
    CHECK_TEXT(d.init("", "", kdetect::EngineKind::kInt8, 0.3f, error), error.c_str());
    const bool write = std::getenv("KESTREL_WRITE_GOLDEN") != nullptr;
    std::ostringstream now;
    for (const char* frame : kFrames) {
        cv::Mat rgb;
        const std::vector<kdetect::Box> boxes = detectFrame(d, frame, rgb);
        const vision::Box truth = truthOf(kModels + "golden/" + frame + ".txt", rgb.cols, rgb.rows);
        CHECK_TEXT(!boxes.empty(), (std::string("no detection on ") + frame).c_str());
        CHECK_TEXT(iouWithTruth(boxes[0], truth) >= 0.5f, (std::string("best box misses the drone on ") + frame).c_str());
        CHECK(boxes[0].score >= 0.5f);
        for (const auto& b : boxes) {
            char line[160];
            std::snprintf(line, sizeof line, "%s %.2f %.2f %.2f %.2f %.4f\n", frame, static_cast<double>(b.x0),
                          static_cast<double>(b.y0), static_cast<double>(b.x1), static_cast<double>(b.y1),
                          static_cast<double>(b.score));
            now << line;
        }
    }
    if (write) {
        std::ofstream(kGolden) << now.str();
        return;
    }
    const std::string golden = readFile(kGolden);
    CHECK_TEXT(!golden.empty(), ("missing " + kGolden + " (make golden writes it)").c_str());
    STRCMP_EQUAL(golden.c_str(), now.str().c_str());
}
