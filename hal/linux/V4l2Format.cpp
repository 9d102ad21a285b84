// SPDX-License-Identifier: MIT
#include "hal/linux/V4l2Format.hpp"

#include <linux/videodev2.h>

#include <cerrno>

namespace hal::linux {

using common::Status;

namespace {

constexpr uint32_t kMaxFormatsEnumerated = 64;

Status refuse(V4l2Failure& why, const char* step, int err, Status s) noexcept {
    why.step = step;
    why.err = err;
    return s;
}

Status checkCapabilities(V4l2Device& dev, V4l2Failure& why) noexcept {
    v4l2_capability cap{};
    const int rc = dev.ioctl(VIDIOC_QUERYCAP, &cap);
    if (rc != 0) return refuse(why, "VIDIOC_QUERYCAP", -rc, Status::kUnsupported);
    const uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
    if ((caps & V4L2_CAP_VIDEO_CAPTURE) == 0) return refuse(why, "not a video capture device", 0, Status::kUnsupported);
    if ((caps & V4L2_CAP_STREAMING) == 0) return refuse(why, "no mmap streaming", 0, Status::kUnsupported);
    return Status::kOk;
}

// YUYV is preferred: it is uncompressed and its Y plane is the grey image the detector wants.
Status pickFourcc(V4l2Device& dev, bool allow_mjpeg, uint32_t& fourcc, V4l2Failure& why) noexcept {
    bool yuyv = false;
    bool mjpeg = false;
    for (uint32_t i = 0; i < kMaxFormatsEnumerated; ++i) {
        v4l2_fmtdesc desc{};
        desc.index = i;
        desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        const int rc = dev.ioctl(VIDIOC_ENUM_FMT, &desc);
        if (rc == -EINVAL) break;  // the end of the list
        if (rc != 0) return refuse(why, "VIDIOC_ENUM_FMT", -rc, Status::kIoError);
        yuyv = yuyv || desc.pixelformat == V4L2_PIX_FMT_YUYV;
        mjpeg = mjpeg || desc.pixelformat == V4L2_PIX_FMT_MJPEG;
    }
    if (yuyv) {
        fourcc = V4L2_PIX_FMT_YUYV;
    } else if (mjpeg && allow_mjpeg) {
        fourcc = V4L2_PIX_FMT_MJPEG;
    } else if (mjpeg) {
        return refuse(why, "camera offers only MJPEG and allow_mjpeg is off", 0, Status::kUnsupported);
    } else {
        return refuse(why, "camera offers neither YUYV nor MJPEG", 0, Status::kUnsupported);
    }
    return Status::kOk;
}

// Frame rate is a wish: many drivers (and the Pi's unicam) ignore or lack S_PARM.
void requestFrameRate(V4l2Device& dev, uint32_t fps) noexcept {
    if (fps == 0) return;
    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    parm.parm.capture.timeperframe.numerator = 1;
    parm.parm.capture.timeperframe.denominator = fps;
    (void)dev.ioctl(VIDIOC_S_PARM, &parm);
}

}  // namespace

Status negotiateV4l2Format(V4l2Device& dev, const V4l2Config& config, V4l2Format& out,
                           V4l2Failure& why) noexcept {
    out = V4l2Format{};
    if (config.width_px == 0 || config.height_px == 0) return refuse(why, "zero frame size", 0, Status::kInvalid);
    Status s = checkCapabilities(dev, why);
    if (s != Status::kOk) return s;
    uint32_t fourcc = 0;
    s = pickFourcc(dev, config.allow_mjpeg, fourcc, why);
    if (s != Status::kOk) return s;

    v4l2_format fmt{};
    fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    fmt.fmt.pix.width = config.width_px;
    fmt.fmt.pix.height = config.height_px;
    fmt.fmt.pix.pixelformat = fourcc;
    fmt.fmt.pix.field = V4L2_FIELD_NONE;
    const int rc = dev.ioctl(VIDIOC_S_FMT, &fmt);
    if (rc != 0) return refuse(why, "VIDIOC_S_FMT", -rc, Status::kUnsupported);
    // S_FMT answers with what it set, which may be another size or even another format.
    if (fmt.fmt.pix.pixelformat != fourcc) return refuse(why, "driver changed the pixel format", 0, Status::kUnsupported);
    if (fmt.fmt.pix.width == 0 || fmt.fmt.pix.height == 0) return refuse(why, "driver set a zero size", 0, Status::kUnsupported);

    out.fourcc = fourcc;
    out.width_px = fmt.fmt.pix.width;
    out.height_px = fmt.fmt.pix.height;
    out.compressed = fourcc != V4L2_PIX_FMT_YUYV;
    if (!out.compressed) {
        // Some drivers leave bytesperline 0 or below the packed pitch; YUYV is 2 bytes a pixel.
        const uint32_t packed = out.width_px * 2u;
        out.stride_bytes = fmt.fmt.pix.bytesperline >= packed ? fmt.fmt.pix.bytesperline : packed;
        const uint32_t need = out.stride_bytes * out.height_px;
        out.image_bytes = fmt.fmt.pix.sizeimage >= need ? fmt.fmt.pix.sizeimage : need;
    } else {
        if (fmt.fmt.pix.sizeimage == 0) return refuse(why, "driver gave no MJPEG buffer size", 0, Status::kUnsupported);
        out.image_bytes = fmt.fmt.pix.sizeimage;
    }
    requestFrameRate(dev, config.fps);
    return Status::kOk;
}

}  // namespace hal::linux
