// SPDX-License-Identifier: MIT
#include <cmath>

#include "sim/render/Background.hpp"
#include "sim/render/test/RenderTestUtil.hpp"

#include "CppUTest/TestHarness.h"

using Eigen::Vector3f;
using sim::render::Appearance;
using sim::render::Background;
using sim::render::CameraModel;
using sim::render::GroundTruth;
using sim::render::Renderer;
using sim::render::test::horizonY;
using sim::render::test::imageHash;
using sim::render::test::northPose;
using sim::render::test::oneEnemy;

namespace {

uint64_t renderHash(const Appearance& look, double t_s = 1.0) {
    Renderer r(CameraModel::piCameraV2(320, 240), look);
    sim::world::World w = oneEnemy(Vector3f(12, 1, -21));
    w.addBirds(9, 4, Vector3f(30, 0, 0), 30.0f);
    auto pose = northPose(0.1f, -0.05f, 0.1f);
    pose.w_cam_radps = Vector3f(0.5f, 1.0f, 0.0f);
    cv::Mat img;
    std::vector<GroundTruth> truth;
    r.render(pose, w, t_s, img, truth);
    return imageHash(img);
}

// Mean and standard deviation of one channel over a rectangle.
void stats(const cv::Mat& img, const cv::Rect& r, double& mean, double& sd) {
    cv::Scalar m, s;
    cv::meanStdDev(img(r), m, s);
    mean = m[1];
    sd = s[1];
}

}  // namespace

TEST_GROUP(Image) {
    CameraModel cam = CameraModel::piCameraV2();
    sim::world::World empty;
    cv::Mat img;
    std::vector<GroundTruth> truth;

    void renderWith(const Appearance& look, const sim::world::CameraPose& pose, double t_s = 0.0) {
        Renderer r(cam, look);
        r.render(pose, empty, t_s, img, truth);
    }
};

TEST(Image, SameSeedsGiveIdenticalBytesAndOtherSeedsDoNot) {
    // GIVEN a scene with every effect on WHEN it is rendered twice THEN the bytes match, and any
    // other seed or frame time changes them
    const Appearance look;  // every effect on
    const uint64_t a = renderHash(look);
    CHECK_EQUAL(a, renderHash(look));
    Appearance other = look;
    other.effects_seed += 1;
    CHECK(renderHash(other) != a);
    other = look;
    other.cloud_seed += 1;
    CHECK(renderHash(other) != a);
    other = look;
    other.ground_seed += 1;
    CHECK(renderHash(other) != a);
    // And the noise changes from frame to frame
    CHECK(renderHash(look, 1.0 + 1.0 / 30.0) != a);
}

TEST(Image, RandomisedLooksRepeatForASeedAndDifferAcrossSeeds) {
    // GIVEN randomised looks from seeds 77, 77 and 78 THEN the first two render the same frame
    const Appearance a = Appearance::randomised(77);
    const Appearance b = Appearance::randomised(77);
    const Appearance c = Appearance::randomised(78);
    CHECK(a.sky_zenith_rgb == b.sky_zenith_rgb);
    DOUBLES_EQUAL(a.sun_azimuth_rad, b.sun_azimuth_rad, 0.0);
    CHECK_EQUAL(renderHash(a), renderHash(b));
    CHECK(renderHash(a) != renderHash(c));
}

TEST(Image, SensorNoiseHasTheConfiguredSigma) {
    // GIVEN a flat sky without and with 4-level noise THEN the first is flat and the second has
    // sigma 4 about the same mean
    Appearance look = Appearance::plain();
    double mean0 = 0.0, sd0 = 0.0, mean = 0.0, sd = 0.0;
    renderWith(look, northPose());
    stats(img, cv::Rect(100, 20, 400, 100), mean0, sd0);
    look.noise_sigma = 4.0f;
    renderWith(look, northPose());
    stats(img, cv::Rect(100, 20, 400, 100), mean, sd);
    DOUBLES_EQUAL(0.0, sd0, 1e-9);
    DOUBLES_EQUAL(4.0, sd, 0.4);
    DOUBLES_EQUAL(mean0, mean, 0.3);
}

TEST(Image, ExposureGainScalesBrightness) {
    // GIVEN a mid-grey sky WHEN exposure goes up 1 EV THEN the sky is twice as bright
    Appearance look = Appearance::plain();
    look.sky_zenith_rgb = look.sky_horizon_rgb = Vector3f::Constant(0.3f);
    double base = 0.0, bright = 0.0, sd = 0.0;
    renderWith(look, northPose());
    stats(img, cv::Rect(100, 20, 400, 100), base, sd);
    look.exposure_ev = 1.0f;
    renderWith(look, northPose());
    stats(img, cv::Rect(100, 20, 400, 100), bright, sd);
    DOUBLES_EQUAL(2.0 * base, bright, 1.0);
}

TEST(Image, AutoExposureDarkensABrightScene) {
    // GIVEN a camera looking up at a bright sky WHEN auto exposure is on THEN the frame is darker
    Appearance look = Appearance::plain();
    look.sky_zenith_rgb = look.sky_horizon_rgb = Vector3f::Constant(0.9f);
    double fixed = 0.0, automatic = 0.0, sd = 0.0;
    const auto up = northPose(0.0f, 0.6f);  // mostly sky
    renderWith(look, up);
    stats(img, cv::Rect(100, 20, 400, 100), fixed, sd);
    look.auto_exposure = 1.0f;
    renderWith(look, up);
    stats(img, cv::Rect(100, 20, 400, 100), automatic, sd);
    CHECK(automatic < 0.7 * fixed);
}

TEST(Image, VignettingDarkensTheCorners) {
    // GIVEN a flat sky with vignetting 0.4 THEN the corner is darker than the centre
    Appearance look = Appearance::plain();
    look.vignetting = 0.4f;
    renderWith(look, northPose(0.0f, 0.6f));
    double centre = 0.0, corner = 0.0, sd = 0.0;
    stats(img, cv::Rect(310, 230, 20, 20), centre, sd);
    stats(img, cv::Rect(0, 0, 10, 10), corner, sd);
    CHECK(corner < 0.75 * centre);
}

TEST(Image, PitchRateSmearsTheHorizon) {
    // GIVEN a level camera pitching at 3 rad/s with a 1/100 s exposure (a ~16 px streak)
    Appearance look = Appearance::plain();
    auto pose = northPose();
    renderWith(look, pose);
    const cv::Mat sharp = img.clone();
    look.motion_blur = true;
    look.exposure_s = 0.01f;
    pose.w_cam_radps = Vector3f(3.0f, 0.0f, 0.0f);
    renderWith(look, pose);
    // THEN rows 6 px above the horizon have taken on ground colour, and the midpoint stays put
    const int row = 234;
    CHECK(std::abs(img.at<cv::Vec3b>(row, 320)[1] - sharp.at<cv::Vec3b>(row, 320)[1]) > 10);
    DOUBLES_EQUAL(horizonY(sharp, 320), horizonY(img, 320), 1.0);
    // AND a yaw rate smears sideways only: the horizon row is untouched
    pose.w_cam_radps = Vector3f(0.0f, 3.0f, 0.0f);
    renderWith(look, pose);
    LONGS_EQUAL(sharp.at<cv::Vec3b>(row, 320)[1], img.at<cv::Vec3b>(row, 320)[1]);
}

TEST(Image, JpegRoundTripChangesPixelsRepeatably) {
    // GIVEN a noiseless frame WHEN it goes through JPEG at quality 30 THEN it changes, the same
    // way every time
    Appearance look;
    look.noise_sigma = 0.0f;
    look.jpeg_quality = 0;
    renderWith(look, northPose());
    const cv::Mat raw = img.clone();
    look.jpeg_quality = 30;
    renderWith(look, northPose());
    const cv::Mat once = img.clone();
    renderWith(look, northPose());
    CHECK(cv::norm(raw, once, cv::NORM_L1) > 1000.0);
    CHECK_EQUAL(imageHash(once), imageHash(img));
}

TEST(Image, SunIsDrawnWhereItIs) {
    // GIVEN the sun 10 deg up, straight ahead of a north-facing camera
    Appearance look;
    look.sun_azimuth_rad = 0.0f;
    look.sun_elevation_rad = sim::world::degToRad(10.0f);
    look.noise_sigma = 0.0f;
    look.cloud_cover = 0.0f;
    renderWith(look, northPose());
    const int v = static_cast<int>(cam.cy_px - cam.fy_px * std::tan(look.sun_elevation_rad));
    const cv::Vec3b sun = img.at<cv::Vec3b>(v, 320);
    const cv::Vec3b sky = img.at<cv::Vec3b>(v, 40);
    CHECK(sun[0] > 240 && sun[1] > 240 && sun[2] > 240);
    CHECK(sky[2] < 200);
}

TEST(Image, GroundTextureIsFixedToTheWorld) {
    // GIVEN a ground point seen from two places at the same height and distance but different
    // directions (so the texture filtering is the same)
    const Background bg(cam, Appearance{});
    const Vector3f g(37.0f, -12.0f, 0.0f);
    const Vector3f p1 = g + Vector3f(-40.0f, 0.0f, -15.0f);
    const Vector3f p2 = g + Vector3f(0.0f, 40.0f, -15.0f);
    const Vector3f c1 = bg.shade(p1, (g - p1).normalized());
    const Vector3f c2 = bg.shade(p2, (g - p2).normalized());
    // THEN it has the same colour, and a point 3 m away does not
    CHECK((c1 - c2).norm() < 1e-3f);
    const Vector3f h = g + Vector3f(3.0f, 2.0f, 0.0f);
    CHECK((bg.shade(p1, (h - p1).normalized()) - c1).norm() > 1e-3f);
}

TEST(Image, SkyIsAboveTheGroundBelow) {
    // GIVEN the plain look THEN a ray 11 deg up sees the sky colour and one 11 deg down the darker ground
    const Background bg(cam, Appearance::plain());
    const Vector3f p(0, 0, -20);
    const Vector3f sky = bg.shade(p, Vector3f(1, 0, -0.2f).normalized());
    const Vector3f ground = bg.shade(p, Vector3f(1, 0, 0.2f).normalized());
    CHECK(sky.isApprox(Appearance::plain().sky_horizon_rgb, 1e-4f));
    CHECK(ground.y() < sky.y());
}

TEST(Image, RendersIntoTheCallersBufferFrameAfterFrame) {
    // GIVEN a caller-owned frame of the camera's size, and every effect on (blur included)
    Appearance look;
    Renderer r(cam, look);
    img.create(cam.height_px, cam.width_px, CV_8UC3);
    const uint8_t* buffer = img.data;
    auto pose = northPose();
    pose.w_cam_radps = Vector3f(1.0f, 2.0f, 0.0f);
    // WHEN two frames are rendered
    r.render(pose, empty, 0.0, img, truth);
    r.render(pose, empty, 1.0 / 30.0, img, truth);
    // THEN both landed in that buffer (nothing of the renderer's is handed out)
    POINTERS_EQUAL(buffer, img.data);
}
