// SPDX-License-Identifier: MIT
// kestrel-detect: the firmware's detect pipeline on image files, folders or videos, with
// annotated copies and JSON lines. See kUsage.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tools/kestrel-detect/Detector.hpp"
#include "tools/kestrel-detect/Inputs.hpp"
#include "tools/kestrel-detect/Output.hpp"
#include "tools/kestrel-detect/Progress.hpp"

namespace {

const char* kUsage =
    "usage: kestrel-detect [--model M.kmodel] [--onnx M.onnx] [--out DIR] [--json FILE]\n"
    "                      [--engine int8|opencv] [--threshold T] IMAGES|DIR|VIDEO...\n"
    "Runs the firmware's pipeline (preprocess, engine, SSD decode, stadiametric range on a Pi\n"
    "Camera V2 field of view scaled to the image) on each image, each image and video of a\n"
    "folder, or each frame of a video. Writes one JSON line per image or frame to --json (default\n"
    "stdout): {\"file\", \"frame\", \"boxes\": [{\"x0\",\"y0\",\"x1\",\"y1\" (input pixels), \"score\",\n"
    "\"class\", \"range_m\" (null: no range)}]}, and with --out annotated copies (videos as\n"
    "NAME_detect.avi). An unreadable input is reported and skipped; the exit status is then 1.\n"
    "  --model      model blob (default: the embedded model, models/kestrel-drone.kmodel)\n"
    "  --onnx       its ONNX twin for --engine opencv (default: the model's name with .onnx)\n"
    "  --engine     int8 (the onboard engine, default) or opencv (OpenCV DNN FP32, CPU)\n"
    "  --threshold  score threshold (default 0.5)\n"
    "The embedded model is the trained detector (background, drone); make eval scores it.\n";

struct Options {
    std::string model, onnx, out_dir, json;
    kdetect::EngineKind engine = kdetect::EngineKind::kInt8;
    float threshold = 0.5f;
    std::vector<std::string> inputs;
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool has_value = i + 1 < argc;
        if (a == "--help" || a == "-h") return false;
        if (a == "--model" && has_value) o.model = argv[++i];
        else if (a == "--onnx" && has_value) o.onnx = argv[++i];
        else if (a == "--out" && has_value) o.out_dir = argv[++i];
        else if (a == "--json" && has_value) o.json = argv[++i];
        else if (a == "--threshold" && has_value) o.threshold = std::strtof(argv[++i], nullptr);
        else if (a == "--engine" && has_value) {
            const std::string e = argv[++i];
            if (e != "int8" && e != "opencv") return false;
            o.engine = e == "int8" ? kdetect::EngineKind::kInt8 : kdetect::EngineKind::kOpenCv;
        } else if (a.rfind("--", 0) == 0) return false;
        else o.inputs.push_back(a);
    }
    if (o.onnx.empty() && !o.model.empty())
        o.onnx = std::filesystem::path(o.model).replace_extension(".onnx").string();
#ifdef KESTREL_DEFAULT_ONNX
    if (o.onnx.empty()) o.onnx = KESTREL_DEFAULT_ONNX;
#endif
    return !o.inputs.empty() && o.threshold > 0.0f && o.threshold < 1.0f;
}

class Runner {
public:
    Runner(const Options& o, kdetect::Detector& d, std::ostream& json) : m_o(o), m_det(d), m_json(json) {}

    bool image(const kdetect::Item& item, kdetect::Progress& bar) {
        const cv::Mat bgr = cv::imread(item.path, cv::IMREAD_COLOR);
        if (bgr.empty()) return fail(bar, "cannot read image " + item.path + " (missing, unreadable or not an image)");
        cv::Mat annotated = bgr.clone();
        if (!frame(item.path, 0, bgr, annotated, bar)) return false;
        if (!m_o.out_dir.empty()) {
            const std::string dst = m_o.out_dir + "/" + std::filesystem::path(item.path).filename().string();
            if (!cv::imwrite(dst, annotated)) return fail(bar, "cannot write " + dst);
        }
        return true;
    }

    bool video(const kdetect::Item& item) {
        cv::VideoCapture cap(item.path);
        if (!cap.isOpened()) {
            kdetect::Progress none(0);
            return fail(none, "cannot open video " + item.path);
        }
        kdetect::Progress bar(static_cast<long>(cap.get(cv::CAP_PROP_FRAME_COUNT)));
        const double fps = cap.get(cv::CAP_PROP_FPS) > 0.0 ? cap.get(cv::CAP_PROP_FPS) : 30.0;
        cv::VideoWriter writer;
        cv::Mat bgr, annotated;
        long n = 0;
        for (; cap.read(bgr); ++n) {
            annotated = bgr.clone();
            if (!frame(item.path, n, bgr, annotated, bar)) return false;
            if (!m_o.out_dir.empty() && !writer.isOpened()) {
                const std::string dst = m_o.out_dir + "/" + std::filesystem::path(item.path).stem().string() + "_detect.avi";
                if (!writer.open(dst, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, bgr.size()))
                    return fail(bar, "cannot write " + dst);
            }
            if (writer.isOpened()) writer.write(annotated);
            bar.step(n + 1);
        }
        if (n == 0) return fail(bar, "no frame could be decoded from " + item.path);
        return true;
    }

private:
    bool frame(const std::string& file, long n, const cv::Mat& bgr, cv::Mat& annotated, kdetect::Progress& bar) {
        cv::Mat rgb;
        cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
        const vision::ImageView view{rgb.data, static_cast<uint32_t>(rgb.cols), static_cast<uint32_t>(rgb.rows),
                                     static_cast<uint32_t>(rgb.step[0]), vision::PixelLayout::kRgb24};
        std::vector<kdetect::Box> boxes;
        std::string error;
        if (!m_det.detect(view, boxes, error)) return fail(bar, file + ": " + error);
        m_json << kdetect::jsonLine(file, n, boxes) << '\n' << std::flush;
        kdetect::annotate(annotated, boxes);
        return true;
    }

    bool fail(kdetect::Progress& bar, const std::string& what) {
        bar.breakLine();
        std::fprintf(stderr, "kestrel-detect: %s; skipped\n", what.c_str());
        return false;
    }

    const Options& m_o;
    kdetect::Detector& m_det;
    std::ostream& m_json;
};

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, o)) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    kdetect::Detector detector;
    std::string error;
    if (!detector.init(o.model, o.onnx, o.engine, o.threshold, error)) {
        std::fprintf(stderr, "kestrel-detect: %s\n", error.c_str());
        return 1;
    }
    std::error_code ec;
    if (!o.out_dir.empty() && !std::filesystem::create_directories(o.out_dir, ec) && ec) {
        std::fprintf(stderr, "kestrel-detect: cannot create %s: %s\n", o.out_dir.c_str(), ec.message().c_str());
        return 1;
    }
    std::ofstream json_file;
    if (!o.json.empty()) {
        json_file.open(o.json);
        if (!json_file) {
            std::fprintf(stderr, "kestrel-detect: cannot write %s\n", o.json.c_str());
            return 1;
        }
    }
    Runner run(o, detector, o.json.empty() ? std::cout : json_file);
    const std::vector<kdetect::Item> items = kdetect::expandInputs(o.inputs);
    kdetect::Progress bar(static_cast<long>(items.size()));
    int failed = 0;
    for (size_t i = 0; i < items.size(); ++i) {
        const bool ok = items[i].video ? run.video(items[i]) : run.image(items[i], bar);
        failed += ok ? 0 : 1;
        bar.step(static_cast<long>(i + 1));
    }
    bar.breakLine();
    if (failed > 0) std::fprintf(stderr, "kestrel-detect: %d of %zu inputs failed\n", failed, items.size());
    return failed > 0 ? 1 : 0;
}
