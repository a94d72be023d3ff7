// The frames sidecar (tools/frames/frame_sidecar.hpp) and frame records: what is written reads
// back the same, a damaged or missing file says so naming it, and the cap holds.
#include "tools/frames/frame_sidecar.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "tools/frames/frame_record.hpp"
#include "tools/frames/frames_error.hpp"

namespace talon::frames {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "talon_frames_test_" + name;
}

std::vector<unsigned char> SomeJpeg(int shade) {
  const cv::Mat image(48, 64, CV_8UC3, cv::Scalar(shade, 255 - shade, 128));
  std::vector<unsigned char> bytes;
  cv::imencode(".jpg", image, bytes);
  return bytes;
}

void ExpectErrorMentions(const std::function<void()>& action, const std::string& path,
                         const std::string& what) {
  try {
    action();
    FAIL() << "no FramesError";
  } catch (const FramesError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST(FrameSidecar, PathSitsBesideTheTrace) {
  EXPECT_EQ(SidecarPathFor("out/trace.jsonl"), "out/trace.frames.bin");
  EXPECT_EQ(SidecarPathFor("t"), "t.frames.bin");
}

TEST(FrameSidecar, BlobsReadBackAsWritten) {
  // Given two JPEGs written to a sidecar
  const std::string path = TempPath("round_trip.bin");
  const std::vector<unsigned char> first = SomeJpeg(10), second = SomeJpeg(200);
  BlobRef a, b;
  {
    FrameSidecarWriter writer(path, 1'000'000);
    a = *writer.Append(first);
    b = *writer.Append(second);
    EXPECT_FALSE(writer.full());
    EXPECT_EQ(writer.bytes_written(),
              static_cast<std::int64_t>(kSidecarMagic.size() + first.size() + second.size()));
  }
  // When they are read back, then they are the same bytes
  const FrameSidecarReader reader(path);
  EXPECT_EQ(reader.Read(a, "first frame"), first);
  EXPECT_EQ(reader.Read(b, "second frame"), second);
  EXPECT_EQ(a.offset, static_cast<std::int64_t>(kSidecarMagic.size()));
}

TEST(FrameSidecar, StopsAtTheCapAndSaysSo) {
  const std::string path = TempPath("cap.bin");
  const std::vector<unsigned char> jpeg = SomeJpeg(50);
  const auto cap = static_cast<std::int64_t>(kSidecarMagic.size() + 2 * jpeg.size() + 10);
  FrameSidecarWriter writer(path, cap);
  EXPECT_TRUE(writer.Append(jpeg));
  EXPECT_TRUE(writer.Append(jpeg));
  EXPECT_FALSE(writer.Append(jpeg));  // a third would pass the cap
  EXPECT_TRUE(writer.full());
  EXPECT_FALSE(writer.Append(SomeJpeg(1)));  // and none after, however small
  EXPECT_LE(writer.bytes_written(), cap);
  EXPECT_LE(static_cast<std::int64_t>(std::filesystem::file_size(path)), cap);
}

TEST(FrameSidecar, MissingFileIsAnErrorNamingIt) {
  const std::string path = TempPath("never_written.bin");
  ExpectErrorMentions([&] { FrameSidecarReader reader(path); }, path, "cannot read");
}

TEST(FrameSidecar, OtherFileIsRefused) {
  const std::string path = TempPath("not_frames.bin");
  std::ofstream(path) << "{\"type\":\"header\"}\n";
  ExpectErrorMentions([&] { FrameSidecarReader reader(path); }, path, "not a talon-frames");
}

TEST(FrameSidecar, TruncatedOrDamagedBlobsAreErrorsNamingTheFile) {
  // Given a sidecar of two frames, cut short in the second, and one with a byte overwritten
  const std::string path = TempPath("truncated.bin");
  BlobRef a, b;
  {
    FrameSidecarWriter writer(path, 1'000'000);
    a = *writer.Append(SomeJpeg(1));
    b = *writer.Append(SomeJpeg(2));
  }
  std::filesystem::resize_file(path, b.offset + b.bytes / 2);
  const FrameSidecarReader reader(path);
  EXPECT_NO_THROW(reader.Read(a, "frame at t=1.00 s"));
  ExpectErrorMentions([&] { reader.Read(b, "frame at t=2.00 s"); }, path, "truncated");
  // A reference into the middle of a JPEG is no JPEG.
  ExpectErrorMentions(
      [&] {
        reader.Read({a.offset + 5, a.bytes - 5}, "frame at t=1.00 s");
      },
      path, "damaged");
}

TEST(FrameRecord, JsonRoundTrip) {
  FrameRecord record;
  record.t_s = 12.345;
  record.uav = 1;
  record.width_px = 640;
  record.height_px = 480;
  record.image = {15, 3000};
  record.depth = BlobRef{3015, 800};
  record.detections.push_back({cv::Rect2d(99.5, 49.5, 40, 30), "green", 0.91, -1, false});
  record.tracks.push_back({cv::Rect2d(99.0, 49.0, 41, 31), "green", 0.9, 7, true});
  record.target_id = 3;
  record.target_track_id = 7;
  record.approaching = true;
  const FrameRecord back = FrameRecordFromJson(ToJson(record), "test");
  EXPECT_DOUBLE_EQ(back.t_s, 12.345);
  EXPECT_EQ(back.uav, 1);
  EXPECT_EQ(back.image.offset, 15);
  ASSERT_TRUE(back.depth);
  EXPECT_EQ(back.depth->bytes, 800);
  ASSERT_EQ(back.detections.size(), 1u);
  EXPECT_EQ(back.detections[0].box_px, record.detections[0].box_px);
  EXPECT_EQ(back.detections[0].colour, "green");
  ASSERT_EQ(back.tracks.size(), 1u);
  EXPECT_TRUE(back.tracks[0].confirmed);
  ASSERT_NE(back.TargetTrack(), nullptr);
  EXPECT_EQ(back.TargetTrack()->track_id, 7);
  EXPECT_TRUE(back.approaching);
}

TEST(FrameRecord, RecordWithoutItsImageIsAnErrorNamingTheLine) {
  FrameRecord record;
  record.width_px = 4;
  record.height_px = 3;
  record.image = {15, 10};
  nlohmann::json json = ToJson(record);
  json.erase("image");
  ExpectErrorMentions([&] { FrameRecordFromJson(json, "trace.jsonl:12"); }, "trace.jsonl:12",
                      "\"image\"");
  json["image"] = {15, 10};
  json["uav"] = 1e114;  // refused before any cast: a cast would be undefined behaviour
  ExpectErrorMentions([&] { FrameRecordFromJson(json, "trace.jsonl:14"); }, "trace.jsonl:14",
                      "\"uav\"");
  json["uav"] = 0;
  json["image"] = {std::int64_t{1} << 62, std::int64_t{1} << 62};
  ExpectErrorMentions([&] { FrameRecordFromJson(json, "trace.jsonl:15"); }, "trace.jsonl:15",
                      "\"offset\"");
  json["image"] = {15, 10};
  json["detections"] = {{{"box", "wide"}}};
  ExpectErrorMentions([&] { FrameRecordFromJson(json, "trace.jsonl:13"); }, "trace.jsonl:13",
                      "box");
}

}  // namespace
}  // namespace talon::frames
