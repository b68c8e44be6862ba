#pragma once
// The out-front camera picture (Appendix C.4.1) from any GStreamer source,
// pulled as RGB frames through an appsink without ever blocking the caller.
//
// `source` is either
//  - a URI (it holds "://"): file:///x.mp4, rtsp://..., v4l2:///dev/video0;
//    it is played through uridecodebin, or
//  - a gst-launch pipeline description. If it names no appsink, the
//    station appends "! videoconvert ! video/x-raw,format=RGB ! appsink",
//    e.g. for the vehicle's RTP/H.264 stream:
//      udpsrc port=5600 caps="application/x-rtp,media=video,encoding-name=H264,
//      clock-rate=90000" ! rtph264depay ! avdec_h264
//    A description that names its own appsink must give it caps RGB.
//
// The appsink keeps only the newest frame (max-buffers=1, drop=true) and
// does not sync to the clock: the station's loop takes what has arrived and
// its own FrameDelayBuffer adds the delay.
#include <memory>
#include <stdexcept>
#include <string>

#include "station/image.h"

namespace reckon::station {

// One decoded picture and the station's clock when it was taken from the
// appsink: the time stamp that its telemetry tag and delay are counted from.
struct VideoFrame {
  RgbImage image;
  double arrival_s = 0.0;
};

// The pipeline cannot be built here: an element (a plugin) is missing, or
// the description does not parse. The message names the element or GStreamer's
// reason; missing_element() is the element's name when that was the cause.
class VideoUnavailable : public std::runtime_error {
 public:
  VideoUnavailable(const std::string& what, std::string missing_element = {})
      : std::runtime_error(what), missing_(std::move(missing_element)) {}
  const std::string& missing_element() const { return missing_; }

 private:
  std::string missing_;
};

// True when GStreamer has an element factory of this name (a plugin test).
bool gstreamer_has_element(const std::string& name);

class VideoSource {
 public:
  // Builds and starts the pipeline. VideoUnavailable when it cannot be built;
  // InputError naming "video" for an empty source.
  explicit VideoSource(const std::string& source);
  ~VideoSource();
  VideoSource(const VideoSource&) = delete;
  VideoSource& operator=(const VideoSource&) = delete;

  // Takes the newest frame if one has arrived since the last call, without
  // waiting (a zero timeout). It is copied into `frame` (no allocation when
  // the size is unchanged) and tagged with `now_s`, the station's clock, as
  // its arrival time stamp. False (and `frame` untouched) when no new frame
  // is there.
  bool try_pull(VideoFrame& frame, double now_s);

  long frames_pulled() const;
  // The pipeline's first error or end of stream, in one line for the
  // conductor; empty while it plays.
  std::string status() const;
  const std::string& pipeline_description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reckon::station
