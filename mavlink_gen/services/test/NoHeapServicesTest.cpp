// SPDX-License-Identifier: MIT
// After init, the parameter server, the STATUSTEXT queue and the router never touch the heap:
// parsing on every link, forwarding, listing, reads, accepted and refused sets, long texts.
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/Router.hpp"
#include "mavlink_gen/services/StatusText.hpp"
#include "test/no_heap/HeapGuard.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {
using namespace mavlink_gen;
using namespace mavlink_gen::services;

struct Tunables {
    float k1 = 0;
    int32_t n = 0;
    bool flag = false;
};

struct CountingLink final : LinkOutput {
    size_t frames = 0;
    bool write(common::ConstByteSpan) noexcept override {
        ++frames;
        return true;
    }
};

// kestrel's local endpoint: parameter server behind the router, replies framed into a stack
// buffer and fed back through the local link, texts through the queue.
struct Kestrel final : FrameSink, ParamTransport {
    Router* router = nullptr;
    ParamServer* server = nullptr;
    StatusTextQueue texts;
    Framer framer{1, 191};
    size_t link = 0;
    uint64_t now_us = 0;
    void onFrame(const FrameView& f) noexcept override { server->onFrame(f, now_us, *this); }
    void sendParamValue(const ParamValue& v) noexcept override {
        uint8_t buf[kMaxFrameLen];
        const size_t n = framer.write(common::ByteSpan(buf, sizeof buf), v);
        router->input(link, common::ConstByteSpan(buf, n), now_us);
    }
    void sendStatusText(uint8_t severity, const char* text) noexcept override {
        (void)texts.post(static_cast<Severity>(severity), text);
    }
};

Tunables g_t;
ParamDesc g_table[3];
ParamServer* g_server = nullptr;
Router g_router;
CountingLink g_ap, g_gcs;
Kestrel g_kestrel;

uint8_t g_in[4096];
size_t g_inLen = 0;

template <typename M>
void append(const M& m, uint8_t sys, uint8_t comp, uint8_t seq) {
    g_inLen += encodeMessage(common::ByteSpan(g_in + g_inLen, sizeof g_in - g_inLen), FrameHeader{seq, sys, comp}, m);
}
}  // namespace

TEST_GROUP(ServicesNoHeap) {};

TEST(ServicesNoHeap, ParamsTextsAndRoutingAfterInit) {
    // Init (may allocate: nothing here does, but it is outside the proof).
    g_table[0] = realParam("KST_K1", &g_t.k1, 0, 10, 1.5f);
    g_table[1] = int32Param("KST_N", &g_t.n, 0, 100, 3);
    g_table[2] = boolParam("KST_FLAG", &g_t.flag, false);
    static ParamServer server{1, 191, common::Span<const ParamDesc>(g_table)};
    g_server = &server;
    CHECK(server.init() == common::Status::kOk);
    const int ap = g_router.addLink(g_ap);
    const int gcs = g_router.addLink(g_gcs);
    g_kestrel.router = &g_router;
    g_kestrel.server = &server;
    g_kestrel.link = static_cast<size_t>(g_router.addLocal(1, 191, g_kestrel));
    append(Heartbeat{}, 1, 1, 0);
    const size_t ap_bytes = g_inLen;
    ParamRequestList list;
    list.target_system = 1;
    list.target_component = 0;
    append(list, 255, 190, 0);
    ParamSet set;
    set.target_system = 1;
    set.target_component = 191;
    set.param_id[0] = 'K', set.param_id[1] = 'S', set.param_id[2] = 'T', set.param_id[3] = '_';
    set.param_id[4] = 'K', set.param_id[5] = '1';
    set.param_type = 9;
    set.param_value = 2.0f;
    append(set, 255, 190, 1);
    set.param_value = 50.0f;  // refused: a STATUSTEXT and the old value
    append(set, 255, 190, 2);
    ParamRequestRead read;
    read.target_system = 1;
    read.target_component = 191;
    read.param_index = 1;
    append(read, 255, 190, 3);
    CommandLong cmd;
    cmd.target_system = 1;
    cmd.target_component = 1;
    append(cmd, 255, 190, 4);

    heap_guard::arm();
    g_router.input(static_cast<size_t>(ap), common::ConstByteSpan(g_in, ap_bytes), 0);
    g_router.input(static_cast<size_t>(gcs), common::ConstByteSpan(g_in + ap_bytes, g_inLen - ap_bytes), 1000);
    for (uint64_t t = 1000; t < 100000; t += 1000) {
        g_kestrel.now_us = t;
        server.update(t, g_kestrel);
    }
    events::fault(g_kestrel.texts, "a long fault text that needs more than one STATUSTEXT chunk to carry it");
    Statustext st;
    size_t chunks = 0;
    while (g_kestrel.texts.pop(st)) ++chunks;
    heap_guard::disarm();

    LONGS_EQUAL(0, heap_guard::allocations());
    DOUBLES_EQUAL(2.0, g_t.k1, 0);
    CHECK(chunks >= 3);                 // the refusal and the two-chunk fault
    CHECK(g_gcs.frames >= 1 + 3 + 3);   // heartbeat, list, set replies, read reply
    CHECK(g_ap.frames >= 1);            // the command
    LONGS_EQUAL(1, server.refusedSets());
}
