// SPDX-License-Identifier: MIT
#include "firmware/App.hpp"

#include "firmware/Log.hpp"
#include "firmware/Schedule.hpp"
#include "mavlink_gen/services/Messages.hpp"
#include "vision/DefaultModel.hpp"

namespace fw {

App::App(const AppHal& hal, const AppConfig& config) noexcept
    : m_hal(hal),
      m_config(config),
      m_params(config.guidance),
      m_autopilot(config.autopilot_sysid, 1),
      m_vehicle(config.autopilot_sysid),
      m_commands(config.autopilot_sysid, mavlink_gen::services::kOwnCompId),
      m_signer(config.signing.key, config.signing.link_id),
      m_verifier(config.signing.key, config.signing.require ? mavlink_gen::SignPolicy::kRequireSigned
                                                            : mavlink_gen::SignPolicy::kPermissive),
      m_outbox(config.autopilot_sysid, mavlink_gen::services::kOwnCompId, config.signing.enabled ? &m_signer : nullptr),
      m_links(hal.autopilot, hal.ground_station),
      m_paramServer(config.autopilot_sysid, mavlink_gen::services::kOwnCompId, m_paramTable.bind(m_params),
                    GuidanceParamTable::accept, &m_params),
      m_paramTx(m_outbox, m_texts),
      m_mavRx(hal.clock, m_links, RxServices{m_autopilot, m_vehicle, m_commands, m_paramServer, m_paramTx},
              config.signing.enabled ? &m_verifier : nullptr, config.signing.unix_minus_monotonic_us),
      m_camera(hal.camera, m_frame),
      m_detect(hal.clock, m_camera, m_frame, m_detections, cfg::kDetectSliceUs),
      m_detectionsIn(hal.clock, hal.detections, m_detections),
      m_gnc(hal.clock, config.guidance,
            GncTask::Links{m_autopilot, m_vehicle, m_commands, m_outbox, m_detections, m_window, m_params, m_paramServer}),
      m_heartbeat(m_outbox, m_autopilot.status().link_ok),
      m_mavTx(hal.clock, m_links, m_outbox, MavTxTask::Services{m_commands, m_paramServer, m_paramTx, m_texts},
              config.signing.enabled ? &m_signer : nullptr, config.signing.unix_minus_monotonic_us),
      m_health(*this),
      m_executive(hal.clock, kSchedule, kSlotCount, m_runnables, cfg::kMinorFramePeriodUs, kMajorFrame) {
    m_frame.data = m_frameBytes;
    m_frame.capacity = sizeof m_frameBytes;
}

common::Status App::initParams() noexcept {
    if (m_paramsReady) return common::Status::kOk;
    // init() writes each row's default; the configured values are what this App starts from.
    const guidance::Params configured = m_params;
    if (m_paramServer.init() != common::Status::kOk) {
        logLine(Severity::kCritical, "app: the parameter table is unusable");
        return common::Status::kInvalid;
    }
    m_params = configured;
    m_paramServer.markSaved(m_paramServer.changeCount());
    m_paramsReady = true;
    return common::Status::kOk;
}

common::Status App::init() noexcept {
    if (initParams() != common::Status::kOk) return common::Status::kInvalid;
    const guidance::ParamCheck check = guidance::validate(m_params);
    if (!check.ok) {
        logLine(Severity::kCritical, "app: parameter %s out of range; refusing to run", check.bad_name);
        return common::Status::kInvalid;
    }
    if (!m_links.bind(m_config.autopilot_sysid, mavlink_gen::services::kOwnCompId, m_mavRx)) {
        logLine(Severity::kCritical, "app: the MAVLink router has no room for the links");
        return common::Status::kInvalid;
    }
    m_links.router().setTap(m_hal.tap);
    vision::ErrorText model_error;
    const common::ConstByteSpan blob = m_config.model_blob.empty() ? vision::defaultModelBlob() : m_config.model_blob;
    if (m_detect.init(blob, common::ByteSpan(m_arena, sizeof m_arena), model_error) != common::Status::kOk) {
        logLine(Severity::kCritical, "app: detector model refused: %s", model_error.text());
        return common::Status::kInvalid;
    }
    m_detect.setAccelerator(m_hal.accelerator);
    // The decoder follows CONF_MIN, CONF_GND and CONF_LOOK as guidance applies them, after an
    // encounter like the rest.
    const guidance::Pipeline& pipe = m_gnc.pipeline();
    m_detect.followConfidence(&pipe.confidenceMin(), &pipe.confidenceGround(), &pipe.confidenceLook());
    m_detect.setWindowHint(&m_window);
    m_runnables[kSlotMavRx] = &m_mavRx;
    m_runnables[kSlotCamera] = &m_camera;
    m_runnables[kSlotDetect] = &m_detect;
    m_runnables[kSlotDetectionsIn] = &m_detectionsIn;
    m_runnables[kSlotGnc] = &m_gnc;
    m_runnables[kSlotHeartbeat] = &m_heartbeat;
    m_runnables[kSlotMavTx] = &m_mavTx;
    m_runnables[kSlotHealth] = &m_health;
    for (Runnable* r : m_runnables) {
        if (r == nullptr) {
            logLine(Severity::kCritical, "app: a schedule slot has no runnable");
            return common::Status::kInvalid;
        }
    }
    m_executive.start();
    m_ready = true;
    logLine(Severity::kInfo, "app: ready, %u tasks, minor frame %u us, major frame %u, profile %s",
            static_cast<unsigned>(kSlotCount), static_cast<unsigned>(cfg::kMinorFramePeriodUs),
            static_cast<unsigned>(kMajorFrame),
            m_config.guidance.profile == guidance::Profile::kPaper ? "paper" : "corrected");
    return common::Status::kOk;
}

void App::runFrame() noexcept {
    if (m_ready) m_executive.runFrame();
}

size_t App::pools(PoolReport (&out)[kPoolCount]) const noexcept {
    out[0] = {"mavlink_outbox", Outbox::kCapacityBytes, m_outbox.highWater(), m_outbox.framesDropped()};
    out[1] = {"mavlink_streams", mavlink_gen::Parser::kMaxStreams, m_mavRx.parser().streamCount(),
              m_mavRx.parser().stats().stream_overflow};
    out[2] = {"command_slots", mavlink_gen::services::CommandClient::kSlots, 0, m_commands.refusedBusy()};
    out[3] = {"tracks", guidance::kTrackCapacity, m_gnc.pipeline().tracker().confirmedCount(),
              m_gnc.pipeline().tracker().rejectedFull()};
    out[4] = {"frame_buffer", m_frame.capacity, m_frame.bytes(), 0};
    out[8] = {"inference_arena", sizeof m_arena,
              m_detect.ready() ? static_cast<size_t>(m_detect.engine().arenaBytesNeeded()) : size_t{0}, 0};
    out[5] = {"statustext_queue", mavlink_gen::services::StatusTextQueue::kCapacity, m_texts.pending(), m_texts.dropped()};
    const FrameQueue& ap = m_links.txQueue(LinkSet::kAutopilot);
    out[6] = {"tx_autopilot", FrameQueue::kCapacityBytes, ap.highWater(), ap.framesDropped()};
    const bool gcs = m_links.byteLinks() > 1;
    const FrameQueue& gq = m_links.txQueue(gcs ? LinkSet::kGroundStation : LinkSet::kAutopilot);
    out[7] = {gcs ? "tx_ground_station" : "tx_ground_station (unused)", FrameQueue::kCapacityBytes,
              gcs ? gq.highWater() : 0, gcs ? gq.framesDropped() : 0};
    out[9] = {"detection_frames", DetectionBuffer::kDepth, m_detections.highWater(), m_detections.overwritten()};
    return kPoolCount;
}

void HealthTask::run(const Tick&) noexcept {
    ++m_reports;
    const Executive& e = m_app.executive();
    const uint64_t elapsed = e.elapsedUs();
    const unsigned load_pct = elapsed == 0 ? 0u : static_cast<unsigned>(e.busyUs() * 100u / elapsed);
    const auto& ap = m_app.autopilot().status();
    logLine(Severity::kInfo,
            "health: t=%llus load=%u%% slips=%llu link=%s mode=%u/%u gnc=%s cam=%llu camerr=%llu rx=%lluB "
            "frames=%llu crc=%u det=%u inf=%u sp=%u",
            static_cast<unsigned long long>(elapsed / 1000000u), load_pct,
            static_cast<unsigned long long>(e.frameSlips()), ap.link_ok ? "up" : "down",
            static_cast<unsigned>(ap.main_mode), static_cast<unsigned>(ap.sub_mode),
            guidance::stateName(m_app.gnc().pipeline().modes().state()),
            static_cast<unsigned long long>(m_app.camera().frames()),
            static_cast<unsigned long long>(m_app.camera().errors()),
            static_cast<unsigned long long>(m_app.mavRx().bytesIn()),
            static_cast<unsigned long long>(m_app.mavRx().parser().stats().frames_ok),
            static_cast<unsigned>(m_app.mavRx().parser().stats().crc_errors),
            static_cast<unsigned>(m_app.detectionsIn().accepted()), static_cast<unsigned>(m_app.detect().inferences()),
            static_cast<unsigned>(m_app.gnc().setpointsSent()));
}

}  // namespace fw
