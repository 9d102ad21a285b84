// SPDX-License-Identifier: MIT
// kestrel-detect end to end: the built binary on a temporary folder of generated images (one of
// them corrupt) and a short video; the JSON lines, the annotated outputs and the error report.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "CppUTest/TestHarness.h"
#include "tools/kestrel-detect/Inputs.hpp"
#include "tools/kestrel-detect/Output.hpp"

namespace fs = std::filesystem;

namespace {
cv::Mat scene(int w, int h, int shift) {
    cv::Mat m(h, w, CV_8UC3, cv::Scalar(200, 160, 120));
    cv::circle(m, cv::Point(w / 3 + shift, h / 2), h / 10, cv::Scalar(30, 30, 30), -1);
    cv::rectangle(m, cv::Point(w / 2, h / 4), cv::Point(w / 2 + w / 8, h / 4 + 10), cv::Scalar(250, 250, 250), -1);
    return m;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

int runTool(const std::string& args, const fs::path& err) {
    const std::string cmd = std::string(KESTREL_DETECT_BIN) + " " + args + " 2>" + err.string();
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
}  // namespace

TEST_GROUP(KestrelDetect) {
    fs::path dir;
    void setup() override {
        char tmpl[] = "/tmp/kestrel-detect-test-XXXXXX";
        CHECK(mkdtemp(tmpl) != nullptr);
        dir = tmpl;
        fs::create_directories(dir / "in");
        CHECK(cv::imwrite((dir / "in" / "a.png").string(), scene(640, 480, 0)));
        CHECK(cv::imwrite((dir / "in" / "b.jpg").string(), scene(320, 200, 10)));
        std::ofstream(dir / "in" / "c.png") << "this is not a PNG";
        std::ofstream(dir / "in" / "notes.txt") << "not an input";
    }
    void teardown() override { fs::remove_all(dir); }
};

TEST(KestrelDetect, AFolderGivesOneJsonLinePerReadableImageAndNamesTheCorruptOne) {
    // WHEN the tool runs on the folder
    const int rc = runTool((dir / "in").string() + " --out " + (dir / "ann").string() + " --json " +
                           (dir / "out.jsonl").string(), dir / "err.txt");
    // THEN the corrupt file is reported by name, the others are processed, and the status says so
    LONGS_EQUAL(1, rc);
    const std::string err = slurp(dir / "err.txt");
    CHECK(err.find("c.png") != std::string::npos);
    CHECK(err.find("a.png") == std::string::npos);
    const std::vector<std::string> json = lines(slurp(dir / "out.jsonl"));
    LONGS_EQUAL(2, json.size());
    CHECK(json[0].find("{\"file\": \"" + (dir / "in" / "a.png").string() + "\", \"frame\": 0, \"boxes\": [") == 0);
    CHECK(json[1].find("b.jpg") != std::string::npos);
    for (const std::string& l : json) CHECK(l.back() == '}');
    // and annotated copies keep the input's size
    const cv::Mat a = cv::imread((dir / "ann" / "a.png").string());
    LONGS_EQUAL(640, a.cols);
    CHECK(fs::exists(dir / "ann" / "b.jpg"));
    CHECK_FALSE(fs::exists(dir / "ann" / "c.png"));
}

TEST(KestrelDetect, BothEnginesGiveBoxesInTheInputsPixels) {
    const std::string a = (dir / "in" / "b.jpg").string();
    LONGS_EQUAL(0, runTool(a + " --threshold 0.3 --json " + (dir / "i.jsonl").string(), dir / "e1.txt"));
    LONGS_EQUAL(0, runTool(a + " --threshold 0.3 --engine opencv --json " + (dir / "o.jsonl").string(), dir / "e2.txt"));
    const std::string i8 = slurp(dir / "i.jsonl"), cv = slurp(dir / "o.jsonl");
    CHECK(i8.find("\"x0\"") != std::string::npos);  // the random model boxes something
    CHECK(cv.find("\"x0\"") != std::string::npos);
    // a 320-px-wide image: no x beyond it
    for (const std::string* s : {&i8, &cv}) {
        for (size_t at = s->find("\"x1\": "); at != std::string::npos; at = s->find("\"x1\": ", at + 1))
            CHECK(std::strtod(s->c_str() + at + 6, nullptr) <= 320.5);
    }
}

TEST(KestrelDetect, AVideoGivesOneLinePerFrameAndAnAnnotatedVideo) {
    const fs::path video = dir / "clip.avi";
    {
        cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(320, 240));
        CHECK(w.isOpened());
        for (int i = 0; i < 3; ++i) w.write(scene(320, 240, 4 * i));
    }
    LONGS_EQUAL(0, runTool(video.string() + " --out " + (dir / "ann").string() + " --json " +
                           (dir / "v.jsonl").string(), dir / "err.txt"));
    const std::vector<std::string> json = lines(slurp(dir / "v.jsonl"));
    LONGS_EQUAL(3, json.size());
    CHECK(json[2].find("\"frame\": 2") != std::string::npos);
    cv::VideoCapture out((dir / "ann" / "clip_detect.avi").string());
    CHECK(out.isOpened());
}

TEST(KestrelDetect, AMissingFileIsReportedAndTheRestRuns) {
    const std::string args = (dir / "nope.png").string() + " " + (dir / "in" / "a.png").string() +
                             " --json " + (dir / "m.jsonl").string();
    LONGS_EQUAL(1, runTool(args, dir / "err.txt"));
    CHECK(slurp(dir / "err.txt").find("nope.png") != std::string::npos);
    LONGS_EQUAL(1, lines(slurp(dir / "m.jsonl")).size());
}

TEST(KestrelDetect, BadOptionsPrintTheUsage) {
    LONGS_EQUAL(2, runTool("--engine fp16 x.png", dir / "err.txt"));
    CHECK(slurp(dir / "err.txt").find("usage: kestrel-detect") != std::string::npos);
    CHECK(slurp(dir / "err.txt").find("--threshold") != std::string::npos);
}

TEST(KestrelDetect, LongInputsShowAProgressBarShortOnesDoNot) {
    fs::create_directories(dir / "many");
    for (int i = 0; i < 25; ++i)
        CHECK(cv::imwrite((dir / "many" / (std::to_string(100 + i) + ".png")).string(), scene(160, 120, i)));
    LONGS_EQUAL(0, runTool((dir / "many").string() + " --json " + (dir / "p.jsonl").string(), dir / "p.txt"));
    CHECK(slurp(dir / "p.txt").find("] 25/25") != std::string::npos);
    LONGS_EQUAL(25, lines(slurp(dir / "p.jsonl")).size());
    LONGS_EQUAL(0, runTool((dir / "in" / "a.png").string() + " --json " + (dir / "q.jsonl").string(), dir / "q.txt"));
    STRCMP_EQUAL("", slurp(dir / "q.txt").c_str());
}

TEST(KestrelDetect, JsonLinesEscapeNamesAndWriteNullForNoRange) {
    kdetect::Box b{1.0f, 2.0f, 3.0f, 4.0f, 0.5f, "bird", -1.0f};
    STRCMP_EQUAL("{\"file\": \"a\\\"b\", \"frame\": 7, \"boxes\": [{\"x0\": 1.00, \"y0\": 2.00, \"x1\": 3.00, "
                 "\"y1\": 4.00, \"score\": 0.5000, \"class\": \"bird\", \"range_m\": null}]}",
                 kdetect::jsonLine("a\"b", 7, {b}).c_str());
    b.range_m = 12.25f;
    CHECK(kdetect::jsonLine("x", 0, {b}).find("\"range_m\": 12.25}") != std::string::npos);
}

TEST(KestrelDetect, FoldersKeepImagesAndVideosOnly) {
    const std::vector<kdetect::Item> items = kdetect::expandInputs({(dir / "in").string()});
    LONGS_EQUAL(3, items.size());  // a.png, b.jpg, c.png; not notes.txt
    CHECK(kdetect::isVideoPath("x/Clip.MP4"));
    CHECK_FALSE(items[0].video);
}
