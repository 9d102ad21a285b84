// SPDX-License-Identifier: MIT
#include "firmware/params/GuidanceParamTable.hpp"

#include "guidance/ParamTable.hpp"

namespace fw {
namespace {

float getParam(const void* ctx, size_t key) noexcept {
    return guidance::paramInfo(key).get(*static_cast<const guidance::Params*>(ctx));
}
void setParam(void* ctx, size_t key, float value) noexcept {
    guidance::paramInfo(key).set(*static_cast<guidance::Params*>(ctx), value);
}

}  // namespace

common::Span<const mavlink_gen::services::ParamDesc> GuidanceParamTable::bind(guidance::Params& params) noexcept {
    const guidance::Params defaults{};
    const size_t n = guidance::paramCount();
    m_count = n < kMaxRows ? n : kMaxRows;
    for (size_t i = 0; i < m_count; ++i) {
        const guidance::ParamInfo& g = guidance::paramInfo(i);
        size_t k = 0;
        for (; g.name[k] != '\0' && k < mavlink_gen::services::ParamServer::kIdLen; ++k) {
            const char c = g.name[k];
            m_names[i][k] = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
        }
        m_names[i][k] = '\0';
        m_rows[i] = mavlink_gen::services::accessorParam(m_names[i], &params, i, getParam, setParam, g.min, g.max,
                                                         g.get(defaults), g.integral);
    }
    return common::Span<const mavlink_gen::services::ParamDesc>(m_rows, m_count);
}

bool GuidanceParamTable::accept(void* params, const char** why) noexcept {
    const guidance::ParamCheck c = guidance::validate(*static_cast<const guidance::Params*>(params));
    if (!c.ok && why != nullptr) *why = c.bad_name;
    return c.ok;
}

}  // namespace fw
