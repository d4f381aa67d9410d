// SPDX-License-Identifier: Apache-2.0
// Long work in the window: the status bar says how long the running job still needs, and closing
// the window while it runs asks first — keep working, close once it is done, or stop it and close.
#include <gtest/gtest.h>

#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QThread>

#include <atomic>
#include <functional>
#include <memory>

#include "GuiTestSupport.h"
#include "gui/app/BackgroundTask.h"
#include "gui/app/MainWindow.h"
#include "gui/app/TimeLeft.h"

namespace powdertwin::gui {
namespace {

using testing::app;
using testing::saveScreenshot;
using testing::waitUntil;

// A window running a job that reports 10 % more every 0.2 s of its first second, then 1 % per
// 0.2 s, until told to end.
struct RunningWindow {
  QApplication& application = app();  // before the window
  std::unique_ptr<MainWindow> window{createMainWindow()};
  std::atomic<bool> finish{false}, ran{false};

  RunningWindow() {
    window->show();
    window->task().start("Calibrating", [this](TaskContext& context) {
      for (int i = 0; !finish.load(); ++i) {
        context.checkCancelled();
        context.reportProgress(std::min(0.9, i < 5 ? 0.1 * i : 0.5 + 0.01 * (i - 5)));
        QThread::msleep(200);
      }
      ran = true;
      return std::function<void()>();
    });
  }
  ~RunningWindow() {
    finish = true;
    window->task().waitForFinished();
  }
  QMessageBox* question() const { return window->findChild<QMessageBox*>("closeQuestion"); }
  // Closes the window and waits for the question it asks.
  bool closeAndAsk() {
    window->close();
    return waitUntil([&] { return question() && question()->isVisible(); }, 3000);
  }
};

TEST(LongJob, TimeLeftIsRoundedToWhatMatters) {
  EXPECT_FALSE(secondsLeft(1.0, 0.5).has_value()) << "too early to tell";
  EXPECT_FALSE(secondsLeft(10.0, 0.01).has_value()) << "too little done to tell";
  EXPECT_FALSE(secondsLeft(10.0, -1.0).has_value()) << "share unknown";
  EXPECT_DOUBLE_EQ(*secondsLeft(10.0, 0.25), 30.0);
  EXPECT_EQ(timeLeftText(38.0), "about 40 s left");
  EXPECT_EQ(timeLeftText(0.4), "about 1 s left");
  EXPECT_EQ(timeLeftText(187.0), "about 3 min 10 s left");
  EXPECT_EQ(timeLeftText(7500.0), "about 2 h 05 min left");
}

TEST(LongJob, TheStatusBarSaysHowLongItStillTakes) {
  RunningWindow w;
  auto* left = w.window->findChild<QLabel*>("timeLeft");
  ASSERT_NE(left, nullptr);
  // After 2 s at a pace of 10 % per 0.2 s, then 1 %: a figure in seconds or minutes.
  ASSERT_TRUE(waitUntil([&] { return left->isVisible(); }, 6000));
  EXPECT_TRUE(left->text().startsWith("about ")) << left->text().toStdString();
  EXPECT_TRUE(left->text().endsWith(" left")) << left->text().toStdString();
  saveScreenshot(*w.window, "long_job_time_left");
  w.finish = true;
  ASSERT_TRUE(waitUntil([&] { return !w.window->task().isRunning(); }));
  EXPECT_FALSE(left->isVisible());
}

TEST(LongJob, ClosingWhileItRunsAsksAndKeepsWorkingWhenToldTo) {
  RunningWindow w;
  ASSERT_TRUE(waitUntil([&] { return w.window->task().isRunning(); }));
  EXPECT_FALSE(w.window->close()) << "a running job keeps the window open until the user says";
  ASSERT_TRUE(waitUntil([&] { return w.question() && w.question()->isVisible(); }, 3000));
  EXPECT_TRUE(w.question()->text().contains("Calibrating"));
  w.question()->findChild<QPushButton*>("keepWorking")->click();
  ASSERT_TRUE(waitUntil([&] { return w.question() == nullptr; }, 3000));
  EXPECT_TRUE(w.window->isVisible());
  EXPECT_TRUE(w.window->task().isRunning());

  // Close when done: the window stays until the job ends by itself, and then goes.
  ASSERT_TRUE(w.closeAndAsk());
  w.question()->findChild<QPushButton*>("closeWhenDone")->click();
  waitUntil([] { return false; }, 500);
  EXPECT_TRUE(w.window->isVisible());
  EXPECT_TRUE(w.window->task().isRunning()) << "the job is not stopped";
  w.finish = true;
  ASSERT_TRUE(waitUntil([&] { return !w.window->isVisible(); }, 5000));
  EXPECT_TRUE(w.ran) << "the job ran to its end";
}

TEST(LongJob, StopAndCloseStopsTheJobAndCloses) {
  RunningWindow w;
  ASSERT_TRUE(waitUntil([&] { return w.window->task().isRunning(); }));
  ASSERT_TRUE(w.closeAndAsk());
  saveScreenshot(*w.window, "long_job_close_question");
  w.question()->findChild<QPushButton*>("stopAndClose")->click();
  ASSERT_TRUE(waitUntil([&] { return !w.window->isVisible(); }, 5000));
  EXPECT_FALSE(w.window->task().isRunning());
  EXPECT_FALSE(w.ran) << "the job was cancelled, not finished";
}

}  // namespace
}  // namespace powdertwin::gui
