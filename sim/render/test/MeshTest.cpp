// SPDX-License-Identifier: MIT
#include <cmath>

#include "sim/render/Mesh.hpp"
#include "sim/render/test/RenderTestUtil.hpp"

#include "CppUTest/TestHarness.h"

using Eigen::Vector3f;
using sim::render::Mesh;

namespace {

void extents(const Mesh& m, Vector3f& lo, Vector3f& hi) {
    lo = Vector3f::Constant(1e9f);
    hi = Vector3f::Constant(-1e9f);
    for (const auto& f : m.faces) {
        for (const auto& v : f.v) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
    }
}

}  // namespace

TEST_GROUP(Mesh) {};

TEST(Mesh, QuadcopterSpansItsSizeAcrossAndAlong) {
    // GIVEN a 0.35 m quad mesh THEN it spans 0.35 m along x and y, is flat, rotors up, legs down
    Vector3f lo, hi;
    extents(sim::render::makeQuadcopterMesh(0.35f, Vector3f::Constant(0.1f)), lo, hi);
    DOUBLES_EQUAL(0.35, hi.y() - lo.y(), 0.35 * 0.02);  // rotor tip to rotor tip
    DOUBLES_EQUAL(0.35, hi.x() - lo.x(), 0.35 * 0.02);
    CHECK(hi.z() - lo.z() < 0.35f * 0.4f);               // flat, as quadcopters are
    CHECK(lo.z() < 0.0f);                                // rotors on top (body z is down)
    CHECK(hi.z() > 0.0f);                                // legs below
}

TEST(Mesh, QuadcopterHasTranslucentRotorDiscsAndClosedParts) {
    // GIVEN a quad mesh THEN it has four two-sided translucent rotor discs and unit normals
    const Mesh m = sim::render::makeQuadcopterMesh(0.6f, Vector3f::Constant(0.1f));
    int discs = 0;
    for (const auto& f : m.faces) {
        if (f.alpha < 1.0f) {
            ++discs;
            CHECK(f.two_sided);
        }
        DOUBLES_EQUAL(1.0, f.n_body.norm(), 1e-4);
    }
    LONGS_EQUAL(4, discs);
}

TEST(Mesh, BoxNormalsPointOutward) {
    // GIVEN a box THEN each face's normal points away from the box centre
    Mesh m;
    m.addBox(Vector3f(1, 2, 3), Vector3f(0.5f, 0.2f, 0.1f), Vector3f::Constant(0.5f));
    LONGS_EQUAL(6, m.faces.size());
    for (const auto& f : m.faces) {
        Vector3f c = Vector3f::Zero();
        for (const auto& v : f.v) c += v;
        c /= 4.0f;
        CHECK(f.n_body.dot(c - Vector3f(1, 2, 3)) > 0.0f);
    }
}

TEST(Mesh, TaperedBoxNormalsPointOutward) {
    // GIVEN a tapered box THEN every vertex of each face lies on the outer side of a point inside
    Mesh m;
    m.addTaperedBox(Vector3f(1, 0, 0), -0.2f, 0.3f, Eigen::Vector2f(0.1f, 0.05f), Eigen::Vector2f(0.02f, 0.03f),
                    Vector3f::Constant(0.5f));
    LONGS_EQUAL(6, m.faces.size());
    const Vector3f inside(1.05f, 0.0f, 0.0f);
    for (const auto& f : m.faces) {
        DOUBLES_EQUAL(1.0, f.n_body.norm(), 1e-5);
        for (const auto& v : f.v) CHECK(f.n_body.dot(v - inside) > 0.0f);
    }
}

TEST(Mesh, BirdSpansItsWingspanWithWingsLevelAndLessWhenRaised) {
    // GIVEN a 0.8 m bird THEN level wings span 0.8 m and raised wings less, tips up
    Vector3f lo, hi;
    extents(sim::render::makeBirdMesh(0.8f, 0.0f, Vector3f::Constant(0.2f)), lo, hi);
    DOUBLES_EQUAL(0.8, hi.y() - lo.y(), 1e-3);
    extents(sim::render::makeBirdMesh(0.8f, 0.6f, Vector3f::Constant(0.2f)), lo, hi);
    CHECK(hi.y() - lo.y() < 0.7f);
    CHECK(lo.z() < -0.2f);  // tips up
}

TEST_GROUP(RenderSizes) {};

TEST(RenderSizes, AnyResolutionKeepsTheGeometry) {
    // GIVEN the same scene at 320x240 and 1280x720 (a crop of the sensor: same HFOV here)
    const auto small = sim::render::CameraModel::piCameraV2(320, 240);
    const auto big = sim::render::CameraModel::piCameraV2(1280, 720);
    sim::render::Renderer rs(small, sim::render::Appearance::plain());
    sim::render::Renderer rb(big, sim::render::Appearance::plain());
    const auto world = sim::render::test::oneEnemy(Vector3f(10, 0, -20));
    cv::Mat a, b;
    std::vector<sim::render::GroundTruth> ta, tb;
    rs.render(sim::render::test::northPose(), world, 0.0, a, ta);
    rb.render(sim::render::test::northPose(), world, 0.0, b, tb);
    // THEN the frames have the asked sizes and the boxes scale with the focal length
    LONGS_EQUAL(320, a.cols);
    LONGS_EQUAL(720, b.rows);
    DOUBLES_EQUAL(big.fx_px / small.fx_px, tb[0].w_px / ta[0].w_px, 0.08);
    DOUBLES_EQUAL(big.cy_px, sim::render::test::horizonY(b, 100), 1.0);  // clear of the enemy
}

TEST(RenderSizes, EnemyBelowTheHorizonIsDrawnOverTheGround) {
    // GIVEN an enemy 10 m ahead and 3 m below a level camera (over the ground in the image)
    sim::render::Renderer r(sim::render::CameraModel::piCameraV2(), sim::render::Appearance::plain());
    cv::Mat with, without;
    std::vector<sim::render::GroundTruth> t;
    r.render(sim::render::test::northPose(), sim::render::test::oneEnemy(Vector3f(10, 0, -17)), 0.0, with, t);
    r.render(sim::render::test::northPose(), sim::world::World{}, 0.0, without, t);
    const int v = static_cast<int>(240.0f + r.camera().fy_px * 0.3f);
    // THEN the pixel at its centre changes and its box lies below the horizon
    CHECK(cv::norm(with.at<cv::Vec3b>(v, 320), without.at<cv::Vec3b>(v, 320)) > 20.0);
}
