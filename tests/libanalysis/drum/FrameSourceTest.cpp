// SPDX-License-Identifier: Apache-2.0
// Videos, image sequences and single images in; corrupt, truncated, empty and foreign files out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "libanalysis/common/InputError.h"
#include "libanalysis/drum/DrumAnalysis.h"
#include "libanalysis/drum/FrameSource.h"
#include "tests/libanalysis/drum/SyntheticDrum.h"
#include "tests/support/TestFolder.h"

namespace fs = std::filesystem;
using namespace powdertwin::drum;

namespace {

class FrameSourceTest : public ::testing::Test {
 protected:
  void SetUp() override { dir = powdertwin::testing::testFolder(); }

  // n frames of a bed whose angle steps by 1° per frame.
  std::vector<cv::Mat> frames(int n, drumtest::Look look = {}) {
    std::vector<cv::Mat> out;
    for (int i = 0; i < n; ++i) {
      drumtest::Bed bed;
      bed.angleDeg = 30 + i % 5;
      look.seed = static_cast<unsigned>(i + 1);
      out.push_back(drumtest::drawFrame(bed, look));
    }
    return out;
  }
  fs::path writeVideo(const std::string& name, int fourcc, const std::vector<cv::Mat>& fr) {
    const fs::path p = dir / name;
    cv::VideoWriter w(p.string(), cv::CAP_FFMPEG, fourcc, 25.0, fr[0].size(), false);
    EXPECT_TRUE(w.isOpened()) << name;
    for (const auto& f : fr) w.write(f);
    w.release();
    return p;
  }
  fs::path dir;
};

cv::Point2d meanTruth(int n) {
  cv::Point2d s;
  for (int i = 0; i < n; ++i) {
    drumtest::Bed bed;
    bed.angleDeg = 30 + i % 5;
    s += drumtest::trueCentroid(bed) / n;
  }
  return s;
}

}  // namespace

TEST_F(FrameSourceTest, H264VideoWithNoiseIsMeasuredWithinAPixel) {
  drumtest::Look look;
  look.noise = 6;
  look.gradient = 0.25;
  const fs::path p = writeVideo("bed.mp4", cv::VideoWriter::fourcc('a', 'v', 'c', '1'), frames(10, look));
  const DrumAnalysis a = analyzeDrum(p.string());
  EXPECT_EQ(a.kind, SourceKind::Video);
  EXPECT_EQ(a.frames, 10);
  EXPECT_EQ(a.skippedFrames, 0);
  EXPECT_NEAR(a.fps, 25.0, 1e-6);
  const cv::Point2d t = meanTruth(10);
  EXPECT_NEAR(a.centroidPx.x, t.x, 1.0);
  EXPECT_NEAR(a.centroidPx.y, t.y, 1.0);
  EXPECT_NEAR(a.angleDeg, 32.0, 1.0);
}

TEST_F(FrameSourceTest, TruncatedVideoIsAnalysedAsFarAsItDecodes) {
  const fs::path p = writeVideo("bed.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), frames(20));
  const auto size = fs::file_size(p);
  fs::resize_file(p, size * 55 / 100);
  const DrumAnalysis a = analyzeDrum(p.string());
  EXPECT_GT(a.frames, 3);
  EXPECT_LT(a.frames, 20);
  EXPECT_EQ(a.frames + a.skippedFrames, 20);
  EXPECT_NEAR(a.angleDeg, 32.0, 1.5);
}

TEST_F(FrameSourceTest, CorruptFramesInTheMiddleAreSkippedAndCounted) {
  const fs::path p = writeVideo("bed.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), frames(20));
  const auto size = static_cast<long>(fs::file_size(p));
  {
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(size * 45 / 100);
    const std::string junk(static_cast<std::size_t>(size / 8), '\xA5');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  const DrumAnalysis a = analyzeDrum(p.string());
  EXPECT_GT(a.frames, 5);
  EXPECT_GT(a.skippedFrames, 0);
  EXPECT_LE(a.frames + a.skippedFrames, 20);
}

TEST_F(FrameSourceTest, EmptyMissingAndForeignFilesAreInputErrors) {
  const fs::path empty = dir / "empty.mp4";
  std::ofstream(empty).close();
  EXPECT_THROW(FrameSource{empty.string()}, powdertwin::InputError);
  EXPECT_THROW(FrameSource{(dir / "nope.mp4").string()}, powdertwin::InputError);
  const fs::path text = dir / "notes.mp4";
  std::ofstream(text) << "time,angle\n0,31\n1,32\n";
  EXPECT_THROW(analyzeDrum(text.string()), powdertwin::InputError);
  const fs::path fakePng = dir / "fake.png";
  std::ofstream(fakePng) << "not a png at all";
  EXPECT_THROW(analyzeDrum(fakePng.string()), powdertwin::InputError);
  try {
    analyzeDrum(text.string());
  } catch (const powdertwin::InputError& e) {
    EXPECT_EQ(e.file(), text.string());
  }
  EXPECT_THROW(FrameSource{(dir / "*.tiff").string()}, powdertwin::InputError);  // glob matching nothing
}

TEST_F(FrameSourceTest, SixteenBitColourAndSequences) {
  const auto fr = frames(3);
  // 16-bit gray with a 12-bit range, and a colour JPEG.
  cv::Mat sixteen;
  fr[0].convertTo(sixteen, CV_16U, 16.0);
  cv::imwrite((dir / "avg16.tiff").string(), sixteen);
  cv::Mat colour;
  cv::cvtColor(fr[0], colour, cv::COLOR_GRAY2BGR);
  cv::imwrite((dir / "colour.jpg").string(), colour, {cv::IMWRITE_JPEG_QUALITY, 85});
  drumtest::Bed bed;
  bed.angleDeg = 30;
  const cv::Point2d t = drumtest::trueCentroid(bed);
  for (const char* name : {"avg16.tiff", "colour.jpg"}) {
    const DrumAnalysis a = analyzeDrum((dir / name).string());
    EXPECT_EQ(a.frames, 1) << name;
    EXPECT_NEAR(a.centroidPx.x, t.x, 1.0) << name;
    EXPECT_NEAR(a.centroidPx.y, t.y, 1.0) << name;
    EXPECT_NEAR(a.angleDeg, 30, 1.0) << name;
  }
  fs::create_directories(dir / "seq");
  for (int i = 0; i < 3; ++i) cv::imwrite((dir / "seq" / ("f" + std::to_string(i) + ".png")).string(), fr[static_cast<std::size_t>(i)]);
  const DrumAnalysis folder = analyzeDrum((dir / "seq").string());
  const DrumAnalysis glob = analyzeDrum((dir / "seq" / "f*.png").string());
  EXPECT_EQ(folder.kind, SourceKind::ImageSequence);
  EXPECT_EQ(folder.frames, 3);
  EXPECT_EQ(glob.frames, 3);
  EXPECT_NEAR(folder.angleDeg, 31.0, 1.0);
}

TEST(GrayConversion, SixteenBitIsStretched) {
  cv::Mat m(10, 10, CV_16U, cv::Scalar(1000));
  m(cv::Rect(0, 0, 5, 10)).setTo(cv::Scalar(3000));
  const cv::Mat g = toGray8(m);
  EXPECT_EQ(g.type(), CV_8UC1);
  EXPECT_EQ(g.at<uchar>(0, 0), 255);
  EXPECT_EQ(g.at<uchar>(0, 9), 0);
}

TEST(GrayConversion, RegionEqualsTheRegionOfTheWholeConversion) {
  cv::RNG rng(5);
  const cv::Rect roi(7, 3, 41, 29);
  for (const int type : {CV_8UC3, CV_8UC4, CV_8UC1, CV_16UC1, CV_16UC3}) {
    cv::Mat frame(40, 64, type);
    rng.fill(frame, cv::RNG::UNIFORM, 0, type == CV_16UC1 || type == CV_16UC3 ? 4096 : 256);
    cv::Mat part;
    grayRegion(frame, roi, part);
    ASSERT_EQ(part.size(), roi.size());
    EXPECT_EQ(cv::countNonZero(part != toGray8(frame)(roi)), 0) << "type " << type;
  }
  // A wide region is converted in several bands of rows.
  cv::Mat wide(260, 1300, CV_8UC3);
  rng.fill(wide, cv::RNG::UNIFORM, 0, 256);
  cv::Mat part;
  grayRegion(wide, cv::Rect(150, 10, 1100, 247), part);
  EXPECT_EQ(cv::countNonZero(part != toGray8(wide)(cv::Rect(150, 10, 1100, 247))), 0);
  cv::Mat out;
  EXPECT_THROW(grayRegion(cv::Mat(10, 10, CV_8UC3), cv::Rect(5, 5, 10, 2), out), std::invalid_argument);
}

TEST_F(FrameSourceTest, DecodedFramesConvertToTheFramesNextGives) {
  const std::string path = writeVideo("decoded.mp4", cv::VideoWriter::fourcc('a', 'v', 'c', '1'), frames(4)).string();
  FrameSource gray(path), decoded(path);
  cv::Mat g, f, region;
  int n = 0;
  while (gray.next(g)) {
    ASSERT_TRUE(decoded.nextDecoded(f));
    EXPECT_EQ(f.type(), CV_8UC3);
    grayRegion(f, cv::Rect(0, 0, f.cols, f.rows), region);
    EXPECT_EQ(cv::countNonZero(region != g), 0);
    ++n;
  }
  EXPECT_FALSE(decoded.nextDecoded(f));
  EXPECT_EQ(n, 4);
}
