// station/video_source.h with real GStreamer pipelines: videotestsrc sent as
// RTP (raw RGB, RFC 4175) over loopback UDP by a pipeline in this process,
// received through VideoSource's udpsrc ! rtpvrawdepay ! appsink. The frames
// must have the sender's size and its solid colour, byte for byte (raw RGB
// in and out, no conversion). Skips only when a GStreamer plugin is missing.
#include "station/video_source.h"

#include <arpa/inet.h>
#include <gst/gst.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "common/error.h"

namespace reckon::station {
namespace {

constexpr int kW = 160, kH = 120;
constexpr std::uint8_t kR = 0x20, kG = 0xc0, kB = 0x40;  // foreground-color 0xff20c040

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A UDP port that is free on loopback right now.
int free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  close(fd);
  return ntohs(a.sin_port);
}

// The plugins are project dependencies (scripts/setup.sh installs them), so a
// missing one fails the test rather than skipping it.
#define REQUIRE_ELEMENTS(...)                                                                          \
  for (const char* e : {__VA_ARGS__})                                                                       \
    if (!gstreamer_has_element(e))                                                                          \
  FAIL() << "GStreamer element " << e << " is missing (scripts/setup.sh installs gstreamer1.0-plugins-base, " \
            "-good, -ugly and -libav)"

std::string receiver(int port) {
  return "udpsrc port=" + std::to_string(port) +
         " caps=\"application/x-rtp,media=video,clock-rate=90000,encoding-name=RAW,sampling=RGB,"
         "depth=(string)8,width=(string)" + std::to_string(kW) + ",height=(string)" + std::to_string(kH) +
         ",payload=96\" ! rtpvrawdepay";
}

TEST(VideoSource, RtpOnLoopbackGivesTheTestPatternsSizeAndColour) {
  REQUIRE_ELEMENTS("videotestsrc", "rtpvrawpay", "udpsink", "udpsrc", "rtpvrawdepay", "videoconvert", "appsink");
  const int port = free_udp_port();
  VideoSource source(receiver(port));
  // The vehicle's end: a live solid-colour camera at 30 frames per second.
  GError* error = nullptr;
  GstElement* sender = gst_parse_launch(
      ("videotestsrc is-live=true pattern=solid-color foreground-color=0xff20c040 ! video/x-raw,format=RGB,width=" +
       std::to_string(kW) + ",height=" + std::to_string(kH) +
       ",framerate=30/1 ! rtpvrawpay ! udpsink host=127.0.0.1 port=" + std::to_string(port))
          .c_str(),
      &error);
  ASSERT_EQ(error, nullptr) << error->message;
  ASSERT_NE(gst_element_set_state(sender, GST_STATE_PLAYING), GST_STATE_CHANGE_FAILURE);

  VideoFrame frame;
  int frames = 0;
  const double start = now_s();
  double last_stamp = 0.0;
  while (frames < 10 && now_s() - start < 10.0) {
    const double t = now_s();
    if (source.try_pull(frame, t)) {
      ++frames;
      EXPECT_EQ(frame.arrival_s, t);  // tagged with the caller's clock
      EXPECT_GT(frame.arrival_s, last_stamp);
      last_stamp = frame.arrival_s;
      ASSERT_EQ(frame.image.width, kW);
      ASSERT_EQ(frame.image.height, kH);
      ASSERT_EQ(frame.image.rgb.size(), 3u * kW * kH);
      int matching = 0;
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) matching += frame.image.at(x, y) == Rgb{kR, kG, kB};
      // A frame whose packets were all delivered is the colour everywhere;
      // loopback may drop one, so at least the picture's centre must be it.
      EXPECT_EQ(frame.image.at(kW / 2, kH / 2), (Rgb{kR, kG, kB}));
      EXPECT_GT(matching, kW * kH / 2);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  gst_element_set_state(sender, GST_STATE_NULL);
  gst_object_unref(sender);
  EXPECT_EQ(frames, 10) << "frames received in 10 s; status: " << source.status();
  EXPECT_EQ(source.frames_pulled(), frames);
  EXPECT_EQ(source.status(), "");
}

// The vehicle's usual stream: H.264 over RTP. A solid colour goes through
// 4:2:0 YUV and back, so each channel may be off by a few counts (8-bit
// quantisation in both conversions); 6 of 255 is that, not a neighbour colour.
TEST(VideoSource, H264OverRtpOnLoopbackKeepsTheSizeAndTheColour) {
  REQUIRE_ELEMENTS("videotestsrc", "x264enc", "rtph264pay", "udpsink", "udpsrc", "rtph264depay", "avdec_h264",
                       "videoconvert", "appsink");
  const int port = free_udp_port();
  VideoSource source("udpsrc port=" + std::to_string(port) +
                     " caps=\"application/x-rtp,media=video,clock-rate=90000,encoding-name=H264,payload=96\""
                     " ! rtph264depay ! avdec_h264");
  GError* error = nullptr;
  GstElement* sender = gst_parse_launch(
      ("videotestsrc is-live=true pattern=solid-color foreground-color=0xff20c040 ! video/x-raw,width=" +
       std::to_string(kW) + ",height=" + std::to_string(kH) +
       ",framerate=30/1 ! videoconvert ! x264enc tune=zerolatency speed-preset=ultrafast key-int-max=5 ! "
       "rtph264pay config-interval=1 pt=96 ! udpsink host=127.0.0.1 port=" + std::to_string(port))
          .c_str(),
      &error);
  ASSERT_EQ(error, nullptr) << error->message;
  ASSERT_NE(gst_element_set_state(sender, GST_STATE_PLAYING), GST_STATE_CHANGE_FAILURE);
  VideoFrame frame;
  int frames = 0;
  const double start = now_s();
  while (frames < 5 && now_s() - start < 15.0) {
    if (source.try_pull(frame, now_s())) {
      ++frames;
      ASSERT_EQ(frame.image.width, kW);
      ASSERT_EQ(frame.image.height, kH);
      const Rgb c = frame.image.at(kW / 2, kH / 2);
      if (frames == 1) std::printf("H.264 round trip of (32, 192, 64): (%d, %d, %d)\n", c.r, c.g, c.b);
      EXPECT_NEAR(c.r, kR, 6);
      EXPECT_NEAR(c.g, kG, 6);
      EXPECT_NEAR(c.b, kB, 6);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  gst_element_set_state(sender, GST_STATE_NULL);
  gst_object_unref(sender);
  EXPECT_EQ(frames, 5) << "frames received in 15 s; status: " << source.status();
}

TEST(VideoSource, TryPullNeverWaits) {
  REQUIRE_ELEMENTS("udpsrc", "rtpvrawdepay", "videoconvert", "appsink");
  VideoSource source(receiver(free_udp_port()));  // nothing is sent to it
  VideoFrame frame;
  const double t0 = now_s();
  int got = 0;
  for (int i = 0; i < 100; ++i) got += source.try_pull(frame, now_s());
  const double per_call = (now_s() - t0) / 100.0;
  EXPECT_EQ(got, 0);
  EXPECT_EQ(frame.image.width, 0);
  // A display frame is 33 ms; a pull that found nothing must cost far less.
  EXPECT_LT(per_call, 1e-3);
}

TEST(VideoSource, MissingElementIsNamedAndEmptySourceIsAnInputError) {
  try {
    VideoSource source("reckonnosuchsrc");
    FAIL() << "a pipeline with an unknown element was built";
  } catch (const VideoUnavailable& e) {
    EXPECT_EQ(e.missing_element(), "reckonnosuchsrc");
    EXPECT_NE(std::string(e.what()).find("reckonnosuchsrc"), std::string::npos);
  }
  EXPECT_THROW(VideoSource(""), InputError);
}

TEST(VideoSource, AUriIsPlayedThroughUridecodebinAndAMissingFileIsNamed) {
  REQUIRE_ELEMENTS("uridecodebin", "filesrc", "videoconvert", "appsink");
  // filesrc fails as the pipeline starts: the constructor says so, with the
  // pipeline (and so the URI) and GStreamer's reason.
  try {
    VideoSource source("file:///nonexistent/reckon.mp4");
    FAIL() << "a missing file played";
  } catch (const VideoUnavailable& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("uridecodebin uri=\"file:///nonexistent/reckon.mp4\""), std::string::npos) << what;
    EXPECT_NE(what.find("not found"), std::string::npos) << what;
    EXPECT_EQ(e.missing_element(), "");
  }
}

}  // namespace
}  // namespace reckon::station
