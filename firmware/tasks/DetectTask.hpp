// SPDX-License-Identifier: MIT
#pragma once
#include "firmware/JobSlicer.hpp"
#include "firmware/Runnable.hpp"
#include "firmware/tasks/CameraTask.hpp"
#include "firmware/tasks/FrameScanJob.hpp"

namespace fw {

// Starts a scan on each new frame the camera task delivers and gives it one slice per minor
// frame; holds the camera off the shared frame buffer until the scan is done with it.
class DetectTask final : public Runnable {
public:
    DetectTask(hal::Clock& clock, CameraTask& camera, const hal::FrameBuffer& frame, uint32_t slice_us) noexcept
        : m_camera(camera), m_frame(frame), m_slicer(clock, m_job, slice_us) {}

    void run(const Tick& tick) noexcept override {
        if (!m_job.busy() && m_camera.takeNewFrame()) {
            m_job.begin(m_frame);
            m_camera.setConsumerBusy(true);
        }
        m_slicer.run(tick);
        if (!m_job.busy()) m_camera.setConsumerBusy(false);
    }

    const FrameScanJob& job() const noexcept { return m_job; }
    const JobSlicer& slicer() const noexcept { return m_slicer; }

private:
    CameraTask& m_camera;
    const hal::FrameBuffer& m_frame;
    FrameScanJob m_job;
    JobSlicer m_slicer;
};

}  // namespace fw
