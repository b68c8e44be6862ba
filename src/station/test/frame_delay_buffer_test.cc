// station/frame_delay_buffer.h in closed form: with N buffered frames, the
// frame pushed at display frame k comes out at display frame k + N, with its
// own telemetry tag and arrival stamp, so the added delay is N x 33.3 ms.
#include "station/frame_delay_buffer.h"

#include <gtest/gtest.h>

#include <set>

#include "common/error.h"

namespace reckon::station {
namespace {

constexpr double kFrame_s = 1.0 / 30.0;  // the thesis's 33.3 ms video frame

struct Tag {  // what C.4.1 tagged to each frame: q, theta, alpha, delta_e
  double q, theta, alpha, delta_e;
};

VideoFrame frame_k(long k, int w, int h) {
  VideoFrame f;
  f.image.width = w;
  f.image.height = h;
  f.image.rgb.assign(3 * static_cast<std::size_t>(w * h), static_cast<std::uint8_t>(k % 251));
  f.image.rgb[3 * static_cast<std::size_t>(w * h) - 1] = static_cast<std::uint8_t>(k / 251);
  f.arrival_s = static_cast<double>(k) * kFrame_s;
  return f;
}

Tag tag_k(long k) {
  const double x = static_cast<double>(k);
  return {0.01 * x, 0.1 * x, -0.2 * x, 3.0 + x};
}

TEST(FrameDelayBuffer, FrameKComesOutAtDisplayFrameKPlusNWithItsTelemetry) {
  for (int n : {0, 1, 3, 6}) {  // 0, 33, 100, 200 ms added delay (Table F.3's delays)
    SCOPED_TRACE("N = " + std::to_string(n));
    FrameDelayBuffer<Tag> buffer(n, 8, 6);
    EXPECT_EQ(buffer.delay_frames(), n);
    for (long k = 0; k < 600; ++k) {
      const auto* out = buffer.push(frame_k(k, 8, 6), tag_k(k));
      if (k < n) {
        EXPECT_EQ(out, nullptr) << "display frame " << k;
        continue;
      }
      ASSERT_NE(out, nullptr) << "display frame " << k;
      const long j = k - n;
      EXPECT_EQ(out->display_frame, j);
      EXPECT_EQ(out->video.image.rgb.front(), j % 251);
      EXPECT_EQ(out->video.image.rgb.back(), j / 251);
      EXPECT_EQ(out->telemetry.theta, tag_k(j).theta);  // the tag pushed with frame j, bit for bit
      EXPECT_EQ(out->telemetry.q, tag_k(j).q);
      EXPECT_EQ(out->telemetry.delta_e, 3.0 + static_cast<double>(j));
      // The added delay, in seconds, is N frames of 33.3 ms.
      EXPECT_NEAR(static_cast<double>(k) * kFrame_s - out->video.arrival_s, n * kFrame_s, 1e-12);
    }
    EXPECT_EQ(buffer.frames_pushed(), 600);
  }
}

TEST(FrameDelayBuffer, PreallocatedSlotsAreReusedAtAnUnchangedSize) {
  const int n = 4;
  FrameDelayBuffer<Tag> buffer(n, 320, 240);
  std::set<const std::uint8_t*> storage;
  for (long k = 0; k < 100; ++k) {
    const auto* out = buffer.push(frame_k(k, 320, 240), tag_k(k));
    if (out) storage.insert(out->video.image.rgb.data());
  }
  // Every frame went through the same N + 1 buffers made by the constructor.
  EXPECT_EQ(storage.size(), static_cast<std::size_t>(n + 1));
}

TEST(FrameDelayBuffer, BadDelayOrSizeIsAnInputError) {
  EXPECT_THROW(FrameDelayBuffer<Tag>(-1, 8, 8), InputError);
  EXPECT_THROW(FrameDelayBuffer<Tag>(2, 0, 8), InputError);
}

}  // namespace
}  // namespace reckon::station
