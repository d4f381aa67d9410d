// SPDX-License-Identifier: Apache-2.0
#pragma once
// Long work (reading and evaluating files, running the DEM drum) runs on a worker thread so the
// window never freezes. The job polls TaskContext::checkCancelled() often (at least every few
// hundred milliseconds), which is how "Cancel" stops it within a second.
#include <QObject>
#include <QString>
#include <QFutureWatcher>

#include <atomic>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <utility>

namespace powdertwin::gui {

// Thrown by checkCancelled() inside a job; the task reports it as "cancelled", not as an error.
struct TaskCancelled {};

class BackgroundTask;

// What a running job may touch: the cancel flag, the progress report and the UI thread.
class TaskContext {
 public:
  bool cancelRequested() const noexcept { return cancel_->load(); }
  // The flag itself, for engines that poll one (libdem's RunControl::cancel).
  const std::atomic<bool>* cancelFlag() const noexcept { return cancel_.get(); }
  // Throws TaskCancelled when the user pressed Cancel.
  void checkCancelled() const;
  // fraction in [0, 1], or < 0 for "busy, unknown share". Thread-safe; cheap to call often.
  void reportProgress(double fraction, const QString& message = {}) const;
  // Runs fn later on the UI thread (for live views). Thread-safe.
  void postToUi(std::function<void()> fn) const;

 private:
  friend class BackgroundTask;
  TaskContext(BackgroundTask* owner, std::shared_ptr<std::atomic<bool>> cancel)
      : owner_(owner), cancel_(std::move(cancel)) {}
  BackgroundTask* owner_;
  std::shared_ptr<std::atomic<bool>> cancel_;
};

class BackgroundTask : public QObject {
  Q_OBJECT
 public:
  // A job returns what to do on the UI thread with its result (may be empty).
  using Job = std::function<std::function<void()>(TaskContext&)>;

  explicit BackgroundTask(QObject* parent = nullptr);
  ~BackgroundTask() override;

  // Starts job on a worker thread, or queues it behind the running one (jobs run one at a time,
  // in the order given, so opening a project with several files just works).
  void start(const QString& title, Job job);
  // True while a job runs or waits.
  bool isRunning() const { return running_ || !queue_.empty(); }
  QString title() const { return title_; }
  // Asks the running job to stop (it does at its next checkCancelled()) and drops queued ones.
  void cancel();
  // Blocks until the running job ended and drops the queue (used when the window closes).
  void waitForFinished();

 signals:
  void started(const QString& title);
  void progressChanged(double fraction, const QString& message);
  void succeeded(const QString& title);
  void cancelled(const QString& title);
  // The job threw: error is the exception (see ErrorDialog for turning it into text).
  void failed(const QString& title, std::exception_ptr error);
  // Emitted after succeeded / cancelled / failed of each job.
  void finished();
  // Nothing runs and nothing waits any more.
  void idle();

 private:
  void onWorkerDone();
  void launch(const QString& title, Job job);
  void next();

  QFutureWatcher<void> watcher_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool running_ = false;
  QString title_;
  std::function<void()> apply_;
  std::exception_ptr error_;
  bool wasCancelled_ = false;
  std::deque<std::pair<QString, Job>> queue_;
};

}  // namespace powdertwin::gui

Q_DECLARE_METATYPE(std::exception_ptr)
