// SPDX-License-Identifier: MIT
// The parameter server against a scripted ground station: listing, reads, checked sets.
#include <cmath>

#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/test/ParamPeer.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using mavlink_gen::services::ParamDesc;
using mavlink_gen::services::ParamServer;
using mavlink_gen::services::SetResult;
using services_test::bytewise;
using services_test::fromBytewise;
using services_test::idOf;
using services_test::setId;

TEST_GROUP(ParamServer) {
    services_test::ParamFixture fx;
    services_test::ParamRecorder gcs;
    void setup() override { CHECK(fx.server.init() == common::Status::kOk); }
    template <typename M>
    bool fromGcs(const M& m, uint64_t t_us = 0) {
        bool handled = false;
        services_test::deliver(m, 255, 190, [&](const mavlink_gen::FrameView& f) {
            handled = fx.server.onFrame(f, t_us, gcs);
        });
        return handled;
    }
    void set(const char* name, float wire, uint8_t type, uint8_t sys = 1, uint8_t comp = 191) {
        mavlink_gen::ParamSet s;
        s.target_system = sys;
        s.target_component = comp;
        setId(s.param_id, name);
        s.param_value = wire;
        s.param_type = type;
        fromGcs(s);
    }
    void requestList(uint64_t t_us, uint8_t comp = 191) {
        mavlink_gen::ParamRequestList r;
        r.target_system = 1;
        r.target_component = comp;
        CHECK_TRUE(fromGcs(r, t_us));
    }
};

TEST(ParamServer, InitWritesEveryDefault) {
    DOUBLES_EQUAL(1.5, fx.t.k1, 0);
    LONGS_EQUAL(7, fx.t.count);
    LONGS_EQUAL(1, fx.t.profile);
    CHECK_FALSE(fx.t.has_net);
    LONGS_EQUAL(7, fx.server.count());
    CHECK_FALSE(fx.server.dirty());
}

TEST(ParamServer, InitRefusesABadTable) {
    float f = 0;
    ParamDesc too_long[] = {mavlink_gen::services::realParam("KST_SEVENTEEN_CHR", &f, 0, 1, 0)};
    ParamDesc twice[] = {mavlink_gen::services::realParam("A", &f, 0, 1, 0),
                         mavlink_gen::services::realParam("A", &f, 0, 1, 0)};
    ParamDesc bad_default[] = {mavlink_gen::services::realParam("A", &f, 0, 1, 2)};
    ParamServer a{1, 191, common::Span<const ParamDesc>(too_long)};
    ParamServer b{1, 191, common::Span<const ParamDesc>(twice)};
    ParamServer c{1, 191, common::Span<const ParamDesc>(bad_default)};
    CHECK(a.init() == common::Status::kInvalid);
    CHECK(b.init() == common::Status::kInvalid);
    CHECK(c.init() == common::Status::kInvalid);
    LONGS_EQUAL(0, c.count());
}

TEST(ParamServer, RequestListStreamsEveryValueRateLimited) {
    requestList(0);
    // GIVEN the request at t = 0 WHEN nothing else happens THEN only the first value went out.
    LONGS_EQUAL(1, gcs.values.size());
    for (uint64_t t = 0; t <= 100000; t += 1000) fx.server.update(t, gcs);
    LONGS_EQUAL(7, gcs.values.size());
    for (size_t i = 0; i < gcs.values.size(); ++i) {
        LONGS_EQUAL(i, gcs.values[i].param_index);
        LONGS_EQUAL(7, gcs.values[i].param_count);
    }
    STRCMP_EQUAL("KST_K1", idOf(gcs.values[0]).c_str());
    STRCMP_EQUAL("KST_SPEED_MAX_XY", idOf(gcs.values[3]).c_str());
    CHECK_FALSE(fx.server.listing());
}

TEST(ParamServer, ListingNeverExceedsItsRate) {
    requestList(0);
    fx.server.update(ParamServer::kListIntervalUs / 2, gcs);  // the next one is not due yet
    LONGS_EQUAL(1, gcs.values.size());
    // A caller late by many intervals gets one burst, not everything it missed.
    fx.server.update(ParamServer::kListIntervalUs * 100, gcs);
    LONGS_EQUAL(1 + ParamServer::kListBurst, gcs.values.size());
    fx.server.update(ParamServer::kListIntervalUs * 100, gcs);
    LONGS_EQUAL(1 + ParamServer::kListBurst, gcs.values.size());
}

TEST(ParamServer, ListToAllComponentsIsAnswered) {
    requestList(0, 0);  // QGroundControl asks MAV_COMP_ID_ALL
    CHECK_FALSE(gcs.values.empty());
}

TEST(ParamServer, ReadByIdIncludingSixteenCharNamesAndByIndex) {
    mavlink_gen::ParamRequestRead r;
    r.target_system = 1;
    r.target_component = 191;
    r.param_index = -1;
    setId(r.param_id, "KST_SPEED_MAX_XY");  // fills all 16 bytes, no NUL
    CHECK_TRUE(fromGcs(r));
    r.param_index = 4;
    CHECK_TRUE(fromGcs(r));
    LONGS_EQUAL(2, gcs.values.size());
    STRCMP_EQUAL("KST_SPEED_MAX_XY", idOf(gcs.values[0]).c_str());
    DOUBLES_EQUAL(5.0, gcs.values[0].param_value, 0);
    LONGS_EQUAL(9, gcs.values[0].param_type);
    STRCMP_EQUAL("KST_COUNT", idOf(gcs.values[1]).c_str());
    LONGS_EQUAL(7, fromBytewise(gcs.values[1].param_value));  // INT32 is bytewise
    LONGS_EQUAL(6, gcs.values[1].param_type);
}

TEST(ParamServer, UnknownReadIsNotAnsweredButCounted) {
    mavlink_gen::ParamRequestRead r;
    r.target_system = 1;
    r.target_component = 191;
    r.param_index = -1;
    setId(r.param_id, "KST_NOPE");
    fromGcs(r);
    r.param_index = 7;
    fromGcs(r);
    LONGS_EQUAL(0, gcs.values.size());
    LONGS_EQUAL(2, fx.server.unknownRequests());
}

TEST(ParamServer, AcceptedSetAnswersTheNewValueAndMarksDirty) {
    set("KST_K1", 2.5f, 9);
    DOUBLES_EQUAL(2.5, fx.t.k1, 0);
    LONGS_EQUAL(1, gcs.values.size());
    DOUBLES_EQUAL(2.5, gcs.values[0].param_value, 0);
    LONGS_EQUAL(0, gcs.values[0].param_index);
    CHECK_TRUE(gcs.texts.empty());
    CHECK_TRUE(fx.server.dirty());
    fx.server.markSaved(fx.server.changeCount());
    CHECK_FALSE(fx.server.dirty());
}

TEST(ParamServer, SettingTheSameValueIsNoChange) {
    set("KST_K1", 1.5f, 9);
    LONGS_EQUAL(1, gcs.values.size());
    LONGS_EQUAL(0, fx.server.changeCount());
}

TEST(ParamServer, OutOfRangeSetIsRefusedWithTheUnchangedValueAndAReason) {
    set("KST_K1", 11.0f, 9);
    DOUBLES_EQUAL(1.5, fx.t.k1, 0);
    LONGS_EQUAL(1, gcs.values.size());
    DOUBLES_EQUAL(1.5, gcs.values[0].param_value, 0);
    LONGS_EQUAL(1, gcs.texts.size());
    LONGS_EQUAL(4, gcs.texts[0].first);  // MAV_SEVERITY_WARNING
    STRCMP_EQUAL("param KST_K1 refused: out of range [0, 10]", gcs.texts[0].second.c_str());
    LONGS_EQUAL(1, fx.server.refusedSets());
    CHECK_FALSE(fx.server.dirty());
}

TEST(ParamServer, WrongTypeNanAndInfinityAreRefused) {
    set("KST_K1", bytewise(2), 6);
    set("KST_K1", std::nanf(""), 9);
    set("KST_K1", INFINITY, 9);
    DOUBLES_EQUAL(1.5, fx.t.k1, 0);
    LONGS_EQUAL(3, gcs.values.size());
    LONGS_EQUAL(3, gcs.texts.size());
    STRCMP_EQUAL("param KST_K1 refused: type mismatch", gcs.texts[0].second.c_str());
    STRCMP_EQUAL("param KST_K1 refused: not a finite number", gcs.texts[1].second.c_str());
    STRCMP_EQUAL("param KST_K1 refused: not a finite number", gcs.texts[2].second.c_str());
}

TEST(ParamServer, ValidationHookRefusalRestoresTheOldValue) {
    set("KST_ALT_MIN", 70.0f, 9);  // in range, but above KST_ALT_MAX = 60
    DOUBLES_EQUAL(2.0, fx.t.alt_min_m, 0);
    DOUBLES_EQUAL(2.0, gcs.values[0].param_value, 0);
    STRCMP_EQUAL("param KST_ALT_MIN refused: KST_ALT_MIN must be below KST_ALT_MAX", gcs.texts[0].second.c_str());
    set("KST_ALT_MAX", 80.0f, 9);
    set("KST_ALT_MIN", 70.0f, 9);
    DOUBLES_EQUAL(70.0, fx.t.alt_min_m, 0);
}

TEST(ParamServer, UnknownNameSetGetsOnlyAStatusText) {
    set("KST_NOPE", 1.0f, 9);
    LONGS_EQUAL(0, gcs.values.size());
    STRCMP_EQUAL("param KST_NOPE refused: unknown parameter", gcs.texts[0].second.c_str());
}

TEST(ParamServer, SetForAnotherComponentOrSystemIsIgnored) {
    set("KST_K1", 2.0f, 9, 1, 1);
    set("KST_K1", 2.0f, 9, 2, 191);
    set("KST_K1", 2.0f, 9, 1, 0);  // a set names its component
    DOUBLES_EQUAL(1.5, fx.t.k1, 0);
    LONGS_EQUAL(0, gcs.values.size());
}

TEST(ParamServer, IntegersTravelBytewise) {
    set("KST_COUNT", bytewise(-42), 6);
    LONGS_EQUAL(-42, fx.t.count);
    LONGS_EQUAL(-42, fromBytewise(gcs.values[0].param_value));
    set("KST_COUNT", bytewise(100001), 6);
    LONGS_EQUAL(-42, fx.t.count);
    STRCMP_EQUAL("param KST_COUNT refused: out of range [-100, 100000]", gcs.texts[0].second.c_str());
}

TEST(ParamServer, Uint8AndBoolParameters) {
    set("KST_PROFILE", bytewise(0), 1);
    LONGS_EQUAL(0, fx.t.profile);
    set("KST_HAS_NET", bytewise(1), 1);
    CHECK_TRUE(fx.t.has_net);
    LONGS_EQUAL(1, fromBytewise(gcs.values[1].param_value));
    set("KST_HAS_NET", bytewise(2), 1);
    CHECK_TRUE(fx.t.has_net);
    LONGS_EQUAL(1, gcs.texts.size());
}

TEST(ParamServer, SetValueChecksIntegersAndRanges) {
    const char* why = nullptr;
    CHECK(fx.server.setValue(4, 3.5, &why) == SetResult::kNotInteger);
    STRCMP_EQUAL("not an integer", why);
    CHECK(fx.server.setValue(4, 1e12) == SetResult::kOutOfRange);
    CHECK(fx.server.setValue(0, 10.0) == SetResult::kOk);  // the limit itself is inside
    CHECK(fx.server.setValue(99, 1.0) == SetResult::kUnknownName);
    LONGS_EQUAL(3, fx.server.find("KST_SPEED_MAX_XY_AND_MORE", 16));
    LONGS_EQUAL(-1, fx.server.find("KST_K", 16));
}

namespace {
struct Indexed {
    float v[2] = {0, 0};
};
float getIndexed(const void* ctx, size_t key) { return static_cast<const Indexed*>(ctx)->v[key]; }
void setIndexed(void* ctx, size_t key, float value) { static_cast<Indexed*>(ctx)->v[key] = value; }
}  // namespace

TEST(ParamServer, AccessorParametersGoThroughTheirFunctions) {
    // GIVEN a table reached by index, as guidance::paramInfo() is, one value a whole number
    Indexed store;
    ParamDesc table[] = {
        mavlink_gen::services::accessorParam("KST_GAIN", &store, 0, getIndexed, setIndexed, 0, 5, 1.25f),
        mavlink_gen::services::accessorParam("KST_CONFIRM_M", &store, 1, getIndexed, setIndexed, 1, 10, 3, true),
    };
    ParamServer server{1, 191, common::Span<const ParamDesc>(table)};
    CHECK(server.init() == common::Status::kOk);
    DOUBLES_EQUAL(1.25, store.v[0], 0);
    DOUBLES_EQUAL(3.0, store.v[1], 0);
    // WHEN sets arrive as REAL32
    const char* why = nullptr;
    CHECK(server.setWire(0, 2.5f, 9) == SetResult::kOk);
    CHECK(server.setWire(1, 4.5f, 9, &why) == SetResult::kNotInteger);
    CHECK(server.setWire(1, 4.0f, 9) == SetResult::kOk);
    // THEN the storage behind the functions changed, and the whole-number rule held
    DOUBLES_EQUAL(2.5, store.v[0], 0);
    DOUBLES_EQUAL(4.0, store.v[1], 0);
    STRCMP_EQUAL("not an integer", why);
    LONGS_EQUAL(9, server.paramValue(1).param_type);
    DOUBLES_EQUAL(4.0, server.paramValue(1).param_value, 0);  // REAL32: the float itself
}

TEST(ParamServer, AccessorWithoutFunctionsIsABadTable) {
    ParamDesc table[] = {mavlink_gen::services::accessorParam("KST_X", nullptr, 0, nullptr, nullptr, 0, 1, 0)};
    ParamServer server{1, 191, common::Span<const ParamDesc>(table)};
    CHECK(server.init() == common::Status::kInvalid);
}
