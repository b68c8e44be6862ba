#include "station/video_source.h"

#include <gst/app/gstappsink.h>
#include <gst/gst.h>
#include <gst/video/video.h>

#include <algorithm>
#include <cstring>
#include <mutex>

#include "common/error.h"

namespace reckon::station {
namespace {

constexpr const char* kSinkName = "reckon_video_sink";
// Newest frame only, no clock sync: the station's loop paces the display.
constexpr const char* kSinkTail = " ! videoconvert ! video/x-raw,format=RGB ! appsink name=reckon_video_sink "
                                  "max-buffers=1 drop=true sync=false";

void init_gstreamer() {
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] {
    GError* error = nullptr;
    if (!gst_init_check(nullptr, nullptr, &error)) {
      failure = error ? error->message : "gst_init_check failed";
      if (error) g_error_free(error);
    }
  });
  if (!failure.empty()) throw VideoUnavailable("GStreamer did not start: " + failure);
}

std::string describe(const std::string& source) {
  if (source.find("://") != std::string::npos) return "uridecodebin uri=\"" + source + "\"" + kSinkTail;
  if (source.find("appsink") != std::string::npos) return source;
  return source + kSinkTail;
}

}  // namespace

bool gstreamer_has_element(const std::string& name) {
  init_gstreamer();
  GstElementFactory* f = gst_element_factory_find(name.c_str());
  if (!f) return false;
  gst_object_unref(f);
  return true;
}

struct VideoSource::Impl {
  std::string description;
  GstElement* pipeline = nullptr;
  GstAppSink* sink = nullptr;
  GstBus* bus = nullptr;
  long pulled = 0;
  bool playing = false;  // set_state(PLAYING) succeeded: only then can a negotiation be under way
  std::string status;

  // Debian 12's GStreamer (1.22) rtpvrawdepay sets its source caps, drops
  // its own reference and then configures its buffer pool with them; a
  // pipeline set to NULL in between clears the pad's reference too, and the
  // caps are freed twice (abort in free(); 31 of 150 runs of a source torn
  // down within a millisecond of starting). So a source that started
  // negotiating is let finish: wait (at most kSettleS) for the caps to reach
  // the appsink, then the few milliseconds the pool takes. A source whose
  // caps never come (no data yet, a stream that needs its first frame) is
  // not negotiating and is torn down after the wait.
  static constexpr double kSettleS = 0.2;
  void settle_negotiation() const {
    GstPad* pad = gst_element_get_static_pad(GST_ELEMENT(sink), "sink");
    if (!pad) return;
    bool has_caps = false;
    for (int i = 0; i < static_cast<int>(kSettleS * 1000) && !(has_caps = gst_pad_has_current_caps(pad)); ++i)
      g_usleep(1000);
    gst_object_unref(pad);
    if (has_caps) g_usleep(20000);
  }

  // Error and end-of-stream messages, without waiting; the first one stays.
  void read_bus() {
    while (GstMessage* msg = gst_bus_pop_filtered(bus, static_cast<GstMessageType>(GST_MESSAGE_ERROR | GST_MESSAGE_EOS))) {
      if (status.empty()) {
        if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_EOS) {
          status = "video: end of stream";
        } else {
          GError* error = nullptr;
          gchar* debug = nullptr;
          gst_message_parse_error(msg, &error, &debug);
          status = std::string("video: ") + GST_OBJECT_NAME(GST_MESSAGE_SRC(msg)) + ": " +
                   (error ? error->message : "error");
          if (error) g_error_free(error);
          g_free(debug);
        }
      }
      gst_message_unref(msg);
    }
  }

  void shutdown() {
    if (playing) settle_negotiation();
    if (pipeline) gst_element_set_state(pipeline, GST_STATE_NULL);
    if (bus) gst_object_unref(bus);
    if (sink) gst_object_unref(sink);
    if (pipeline) gst_object_unref(pipeline);
    bus = nullptr;
    sink = nullptr;
    pipeline = nullptr;
    playing = false;
  }
};

VideoSource::VideoSource(const std::string& source) : impl_(std::make_unique<Impl>()) {
  if (source.empty()) throw InputError("video", "\"\"", "give a GStreamer URI or pipeline description");
  init_gstreamer();
  Impl& m = *impl_;
  m.description = describe(source);
  GError* error = nullptr;
  m.pipeline = gst_parse_launch(m.description.c_str(), &error);
  if (error) {
    const std::string why = error->message;
    const bool missing = g_error_matches(error, GST_PARSE_ERROR, GST_PARSE_ERROR_NO_SUCH_ELEMENT);
    g_error_free(error);
    m.shutdown();
    std::string element;
    if (missing) {  // GStreamer's message: "no element \"x264enc\""
      const auto a = why.find('"'), b = why.rfind('"');
      if (a != std::string::npos && b > a) element = why.substr(a + 1, b - a - 1);
    }
    throw VideoUnavailable("video pipeline \"" + m.description + "\": " + why +
                               (missing ? " (a GStreamer plugin is missing; scripts/setup.sh installs them)" : ""),
                           element);
  }
  GstElement* s = gst_bin_get_by_name(GST_BIN(m.pipeline), kSinkName);
  if (!s) s = gst_bin_get_by_name(GST_BIN(m.pipeline), "appsink0");
  if (!s) {
    m.shutdown();
    throw VideoUnavailable("video pipeline \"" + m.description + "\": its appsink must be named " + kSinkName);
  }
  m.sink = reinterpret_cast<GstAppSink*>(s);
  m.bus = gst_element_get_bus(m.pipeline);
  if (gst_element_set_state(m.pipeline, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE) {
    m.read_bus();
    const std::string why = m.status.empty() ? "it would not play" : m.status;
    m.shutdown();
    throw VideoUnavailable("video pipeline \"" + m.description + "\": " + why);
  }
  m.playing = true;
}

VideoSource::~VideoSource() { impl_->shutdown(); }

bool VideoSource::try_pull(VideoFrame& frame, double now_s) {
  Impl& m = *impl_;
  m.read_bus();
  GstSample* sample = gst_app_sink_try_pull_sample(m.sink, 0);  // zero timeout: never waits
  if (!sample) return false;
  GstVideoInfo info;
  GstBuffer* buffer = gst_sample_get_buffer(sample);
  GstMapInfo map;
  bool ok = gst_video_info_from_caps(&info, gst_sample_get_caps(sample)) && buffer &&
            GST_VIDEO_INFO_FORMAT(&info) == GST_VIDEO_FORMAT_RGB && gst_buffer_map(buffer, &map, GST_MAP_READ);
  if (!ok) {
    if (m.status.empty()) m.status = "video: the appsink must give video/x-raw,format=RGB";
    gst_sample_unref(sample);
    return false;
  }
  const int w = GST_VIDEO_INFO_WIDTH(&info), h = GST_VIDEO_INFO_HEIGHT(&info);
  const auto stride = static_cast<std::size_t>(GST_VIDEO_INFO_PLANE_STRIDE(&info, 0));
  const auto row = 3 * static_cast<std::size_t>(w);
  RgbImage& im = frame.image;
  im.width = w;
  im.height = h;
  im.rgb.resize(row * static_cast<std::size_t>(h));  // no allocation at an unchanged size
  // GStreamer pads RGB rows to 4 bytes; an RgbImage's rows are packed.
  for (std::size_t y = 0; y < static_cast<std::size_t>(h) && (y * stride + row) <= map.size; ++y)
    std::memcpy(im.rgb.data() + y * row, map.data + y * stride, row);
  frame.arrival_s = now_s;
  gst_buffer_unmap(buffer, &map);
  gst_sample_unref(sample);
  ++m.pulled;
  return true;
}

long VideoSource::frames_pulled() const { return impl_->pulled; }

std::string VideoSource::status() const {
  impl_->read_bus();
  return impl_->status;
}

const std::string& VideoSource::pipeline_description() const { return impl_->description; }

}  // namespace reckon::station
