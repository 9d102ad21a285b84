// SPDX-License-Identifier: MIT
// What guidance makes of the model's classes: drones range as size class 1; background, birds
// and classes the model does not have never reach the tracker.
#include <cstring>

#include "firmware/detect/ModelClasses.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {

vision::Model threeClassModel() {
    vision::Model m;
    m.numClasses = 3;
    std::strncpy(m.classes[0].name, "background", vision::kClassNameBytes - 1);
    std::strncpy(m.classes[1].name, "drone", vision::kClassNameBytes - 1);
    std::strncpy(m.classes[2].name, "bird", vision::kClassNameBytes - 1);
    return m;
}

}  // namespace

TEST_GROUP(ModelClasses){};

TEST(ModelClasses, ADroneRangesAsTheMediumAirframeAndABirdIsNoTarget) {
    // GIVEN the shipped model's classes (background, drone, bird)
    const vision::Model m = threeClassModel();
    LONGS_EQUAL(1, fw::guidanceClassOf(m, 1));
    LONGS_EQUAL(fw::kNotATarget, fw::guidanceClassOf(m, 2));
    LONGS_EQUAL(fw::kNotATarget, fw::guidanceClassOf(m, 0));
}

TEST(ModelClasses, AClassTheModelDoesNotHaveIsNoTarget) {
    // GIVEN a two-class model (background, drone) THEN index 2 and anything past the table is
    // refused, whatever its unused name slot holds
    vision::Model m = threeClassModel();
    m.numClasses = 2;
    std::strncpy(m.classes[2].name, "drone", vision::kClassNameBytes - 1);
    LONGS_EQUAL(1, fw::guidanceClassOf(m, 1));
    LONGS_EQUAL(fw::kNotATarget, fw::guidanceClassOf(m, 2));
    LONGS_EQUAL(fw::kNotATarget, fw::guidanceClassOf(m, vision::kMaxClasses));
    LONGS_EQUAL(fw::kNotATarget, fw::guidanceClassOf(m, 0xFFFF));
}
