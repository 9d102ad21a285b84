// SPDX-License-Identifier: MIT
// Autosave: one write after a burst of changes settles, a retry after a failed write.
#include <filesystem>
#include <string>

#include "hal/params/ParamAutosave.hpp"
#include "mavlink_gen/services/test/ParamPeer.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using hal::params::ParamAutosave;

TEST_GROUP(ParamAutosave) {
    services_test::ParamFixture fx;
    std::string dir;
    void setup() override {
        CHECK(fx.server.init() == common::Status::kOk);
        char tmpl[] = "/tmp/kestrel-autosave-XXXXXX";
        dir = ::mkdtemp(tmpl);
    }
    void teardown() override { std::filesystem::remove_all(dir); }
};

TEST(ParamAutosave, ABurstOfSetsIsWrittenOnceAfterItSettles) {
    ParamAutosave saver(dir + "/k.params");
    CHECK_FALSE(saver.poll(fx.server, 0));  // nothing changed
    for (int i = 0; i < 10; ++i) {
        (void)fx.server.setValue(0, 1.0 + i * 0.1);
        CHECK_FALSE(saver.poll(fx.server, static_cast<uint64_t>(i) * 100000));
    }
    CHECK_FALSE(saver.poll(fx.server, 900000 + ParamAutosave::kSettleUs - 1));
    CHECK_TRUE(saver.poll(fx.server, 900000 + ParamAutosave::kSettleUs));
    CHECK_FALSE(fx.server.dirty());
    CHECK_FALSE(saver.poll(fx.server, 5000000));
    LONGS_EQUAL(1, saver.saves());
    CHECK_TRUE(std::filesystem::exists(dir + "/k.params"));
}

TEST(ParamAutosave, AFailedWriteIsRetriedLaterAndStaysDirty) {
    const std::string sub = dir + "/later";
    ParamAutosave saver(sub + "/k.params");
    (void)fx.server.setValue(0, 2.0);
    CHECK_FALSE(saver.poll(fx.server, 0));  // the change is seen here
    CHECK_FALSE(saver.poll(fx.server, ParamAutosave::kSettleUs));
    LONGS_EQUAL(1, saver.failures());
    CHECK_TRUE(fx.server.dirty());
    CHECK(!saver.lastError().empty());
    std::filesystem::create_directory(sub);  // the card comes back
    CHECK_FALSE(saver.poll(fx.server, ParamAutosave::kSettleUs + 1000));  // not yet: backoff
    CHECK_TRUE(saver.poll(fx.server, ParamAutosave::kSettleUs + ParamAutosave::kRetryUs));
    CHECK_FALSE(fx.server.dirty());
}
