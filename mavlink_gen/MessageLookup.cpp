// SPDX-License-Identifier: MIT
#include "mavlink/MessageTable.hpp"
#include "mavlink_gen/Frame.hpp"

namespace mavlink_gen {

const MessageInfo* findMessage(uint32_t msgid) noexcept {
    size_t lo = 0;
    size_t hi = kMessageCount;
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        const uint32_t id = kMessageTable[mid].msgid;
        if (id == msgid) return &kMessageTable[mid];
        if (id < msgid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return nullptr;
}

}  // namespace mavlink_gen
