// SPDX-License-Identifier: Apache-2.0
// powdertwin drum analyze | overlay | compare: exit codes, JSON keys, outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include "tests/support/TestFolder.h"

namespace fs = std::filesystem;

namespace {

struct DrumCliRun {
  int code = -1;
  std::string out, err;
};

DrumCliRun drumCli(const std::string& args, const fs::path& dir) {
  const fs::path errFile = dir / "stderr.txt";
  const std::string cmd = std::string("QT_QPA_PLATFORM=offscreen '") + POWDERTWIN_CLI + "' drum " + args + " 2>'" +
                          errFile.string() + "'";
  DrumCliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(errFile);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

// A drum with a straight bed surface at the given angle (positive: rising to the left).
cv::Mat drumFrame(double angleDeg, double fill = 0.5) {
  cv::Mat img(300, 300, CV_8U, cv::Scalar(30));
  cv::circle(img, cv::Point(150, 150), 140, cv::Scalar(90), cv::FILLED);
  cv::circle(img, cv::Point(150, 150), 128, cv::Scalar(210), cv::FILLED);
  const double t = angleDeg * M_PI / 180;
  const double nx = -std::sin(t), ny = std::cos(t);
  const double h = (0.5 - fill) * 2 * 128 * 0.78;  // rough; the tests compare runs, not truth
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const double px = x - 150, py = y - 150;
      if (px * px + py * py <= 128.0 * 128.0 && px * nx + py * ny >= h) img.at<uchar>(y, x) = 50;
    }
  return img;
}

class DrumCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = powdertwin::testing::testFolder();
    cv::VideoWriter w((dir / "exp_44rpm.avi").string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0,
                      cv::Size(300, 300), false);
    for (int i = 0; i < 8; ++i) w.write(drumFrame(30 + i % 3));
    w.release();
    cv::imwrite((dir / "sim.png").string(), drumFrame(40, 0.55));
  }
  fs::path dir;
};

}  // namespace

TEST_F(DrumCommandTest, AnalyzeJsonHasTheDocumentedKeys) {
  const DrumCliRun r = drumCli("analyze '" + (dir / "exp_44rpm.avi").string() + "' --radius-mm 27 --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"frames", "drum", "centroid_px", "angle_deg", "flowing_angle_deg", "fill_fraction", "bed_area_px",
                        "skipped_frames", "centroid_r", "avalanches", "froude", "regime", "version", "parameters"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["frames"], 8);
  EXPECT_EQ(j["skipped_frames"], 0);
  for (const char* k : {"cx", "cy", "r"}) EXPECT_TRUE(j["drum"].contains(k)) << k;
  EXPECT_NEAR(j["drum"]["cx"].get<double>(), 150, 1.0);
  EXPECT_NEAR(j["drum"]["r"].get<double>(), 128, 1.0);
  EXPECT_NEAR(j["angle_deg"].get<double>(), 31.0, 1.0);
  EXPECT_DOUBLE_EQ(j["rpm"].get<double>(), 44.0);  // from the file name
  EXPECT_EQ(j["regime"], "cascading");
  ASSERT_EQ(j["centroid_px"].size(), 2u);
}

TEST_F(DrumCommandTest, SeveralInputsGiveOneRowEach) {
  const DrumCliRun r = drumCli("analyze '" + (dir / "exp_44rpm.avi").string() + "' '" + (dir / "sim.png").string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("exp_44rpm.avi"), std::string::npos);
  EXPECT_NE(r.out.find("sim.png"), std::string::npos);
  const DrumCliRun j = drumCli("analyze '" + (dir / "exp_44rpm.avi").string() + "' '" + (dir / "sim.png").string() + "' --json", dir);
  ASSERT_EQ(j.code, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out).size(), 2u);
}

TEST_F(DrumCommandTest, CompareAndOverlay) {
  const std::string exp = "'" + (dir / "exp_44rpm.avi").string() + "'", sim = "'" + (dir / "sim.png").string() + "'";
  const DrumCliRun c = drumCli("compare " + exp + " " + sim + " --json", dir);
  ASSERT_EQ(c.code, 0) << c.err;
  const auto j = nlohmann::json::parse(c.out);
  for (const char* k : {"centroid_deviation_percent", "mismatch_area_px", "angle_difference_deg", "expansion_difference"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["angle_difference_deg"].get<double>(), 9.0, 1.5);
  EXPECT_GT(j["mismatch_area_px"].get<double>(), 100);
  const fs::path png = dir / "overlay.png";
  const DrumCliRun o = drumCli("overlay " + exp + " " + sim + " -o '" + png.string() + "' --side-by-side", dir);
  ASSERT_EQ(o.code, 0) << o.err;
  const cv::Mat img = cv::imread(png.string());
  EXPECT_EQ(img.cols, 900);
  EXPECT_EQ(img.rows, 300);
}

TEST_F(DrumCommandTest, BadInputExitsTwoWithoutNumbers) {
  std::ofstream(dir / "notes.mp4") << "this is not a video\n";
  std::ofstream(dir / "empty.avi").close();
  for (const std::string& args :
       {"analyze '" + (dir / "notes.mp4").string() + "' --json", "analyze '" + (dir / "empty.avi").string() + "'",
        "analyze '" + (dir / "missing.mp4").string() + "'",
        "analyze '" + (dir / "sim.png").string() + "' --drum 1,2", "analyze '" + (dir / "sim.png").string() + "' --rpm -3",
        "overlay '" + (dir / "sim.png").string() + "' '" + (dir / "notes.mp4").string() + "' -o '" +
            (dir / "x.png").string() + "'",
        "overlay '" + (dir / "sim.png").string() + "' '" + (dir / "sim.png").string() + "' -o '" +
            (dir / "x.txt").string() + "'"}) {
    const DrumCliRun r = drumCli(args, dir);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(r.out.find("centroid") == std::string::npos) << args;
    EXPECT_FALSE(r.err.empty()) << args;
  }
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}
