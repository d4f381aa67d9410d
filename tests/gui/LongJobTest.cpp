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

// A job that reports 10 % more every 0.2 s of its first second, then 1 % per 0.2 s, until told to end.
void startLongJob(MainWindow& window, std::atomic<bool>& finish, std::atomic<bool>& ran) {
  window.task().start("Calibrating", [&finish, &ran](TaskContext& context) {
    for (int i = 0; !finish.load(); ++i) {
      context.checkCancelled();
      context.reportProgress(std::min(0.9, i < 5 ? 0.1 * i : 0.5 + 0.01 * (i - 5)));
      QThread::msleep(200);
    }
    ran = true;
    return std::function<void()>();
  });
}

QMessageBox* closeQuestion(MainWindow& window) { return window.findChild<QMessageBox*>("closeQuestion"); }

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
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  std::atomic<bool> finish{false}, ran{false};
  startLongJob(*window, finish, ran);
  auto* left = window->findChild<QLabel*>("timeLeft");
  ASSERT_NE(left, nullptr);
  // After 2 s at a pace of 10 % per 0.2 s, then 1 %: a figure in seconds or minutes.
  ASSERT_TRUE(waitUntil([&] { return left->isVisible(); }, 6000));
  EXPECT_TRUE(left->text().startsWith("about ")) << left->text().toStdString();
  EXPECT_TRUE(left->text().endsWith(" left")) << left->text().toStdString();
  saveScreenshot(*window, "long_job_time_left");
  finish = true;
  ASSERT_TRUE(waitUntil([&] { return !window->task().isRunning(); }));
  EXPECT_FALSE(left->isVisible());
}

TEST(LongJob, ClosingWhileItRunsAsksAndKeepsWorkingWhenToldTo) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  std::atomic<bool> finish{false}, ran{false};
  startLongJob(*window, finish, ran);
  ASSERT_TRUE(waitUntil([&] { return window->task().isRunning(); }));
  EXPECT_FALSE(window->close()) << "a running job keeps the window open until the user says";
  ASSERT_TRUE(waitUntil([&] { return closeQuestion(*window) && closeQuestion(*window)->isVisible(); }, 3000));
  EXPECT_TRUE(closeQuestion(*window)->text().contains("Calibrating"));
  closeQuestion(*window)->findChild<QPushButton*>("keepWorking")->click();
  ASSERT_TRUE(waitUntil([&] { return closeQuestion(*window) == nullptr; }, 3000));
  EXPECT_TRUE(window->isVisible());
  EXPECT_TRUE(window->task().isRunning());

  // Close when done: the window stays until the job ends by itself, and then goes.
  window->close();
  ASSERT_TRUE(waitUntil([&] { return closeQuestion(*window) && closeQuestion(*window)->isVisible(); }, 3000));
  closeQuestion(*window)->findChild<QPushButton*>("closeWhenDone")->click();
  waitUntil([] { return false; }, 500);
  EXPECT_TRUE(window->isVisible());
  EXPECT_TRUE(window->task().isRunning()) << "the job is not stopped";
  finish = true;
  ASSERT_TRUE(waitUntil([&] { return !window->isVisible(); }, 5000));
  EXPECT_TRUE(ran) << "the job ran to its end";
}

TEST(LongJob, StopAndCloseStopsTheJobAndCloses) {
  app();
  std::unique_ptr<MainWindow> window(createMainWindow());
  window->show();
  std::atomic<bool> finish{false}, ran{false};
  startLongJob(*window, finish, ran);
  ASSERT_TRUE(waitUntil([&] { return window->task().isRunning(); }));
  window->close();
  ASSERT_TRUE(waitUntil([&] { return closeQuestion(*window) && closeQuestion(*window)->isVisible(); }, 3000));
  saveScreenshot(*window, "long_job_close_question");
  closeQuestion(*window)->findChild<QPushButton*>("stopAndClose")->click();
  ASSERT_TRUE(waitUntil([&] { return !window->isVisible(); }, 5000));
  EXPECT_FALSE(window->task().isRunning());
  EXPECT_FALSE(ran) << "the job was cancelled, not finished";
}

}  // namespace
}  // namespace powdertwin::gui
