// SPDX-License-Identifier: Apache-2.0
#include "gui/app/BackgroundTask.h"

#include <QMetaObject>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

namespace powdertwin::gui {

void TaskContext::checkCancelled() const {
  if (cancel_->load()) throw TaskCancelled{};
}

void TaskContext::reportProgress(double fraction, const QString& message) const {
  BackgroundTask* owner = owner_;
  QMetaObject::invokeMethod(
      owner, [owner, fraction, message] { emit owner->progressChanged(fraction, message); },
      Qt::QueuedConnection);
}

void TaskContext::postToUi(std::function<void()> fn) const {
  auto cancel = cancel_;
  // A cancelled run must not keep repainting the window after it was told to stop.
  QMetaObject::invokeMethod(
      owner_, [fn = std::move(fn), cancel] { if (!cancel->load()) fn(); }, Qt::QueuedConnection);
}

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::exception_ptr>();
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &BackgroundTask::onWorkerDone);
}

BackgroundTask::~BackgroundTask() {
  if (running_) {
    cancel();
    watcher_.waitForFinished();
  }
}

void BackgroundTask::start(const QString& title, Job job) {
  if (running_) {
    queue_.emplace_back(title, std::move(job));
    return;
  }
  launch(title, std::move(job));
}

void BackgroundTask::launch(const QString& title, Job job) {
  running_ = true;
  title_ = title;
  apply_ = nullptr;
  error_ = nullptr;
  wasCancelled_ = false;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  emit started(title);
  emit progressChanged(-1.0, title);

  TaskContext context(this, cancel_);
  watcher_.setFuture(QtConcurrent::run([this, context, job = std::move(job)]() mutable {
    // Only the worker writes these; the UI thread reads them after finished().
    try {
      apply_ = job(context);
    } catch (const TaskCancelled&) {
      wasCancelled_ = true;
    } catch (...) {
      if (context.cancelRequested()) wasCancelled_ = true;
      else error_ = std::current_exception();
    }
  }));
}

void BackgroundTask::cancel() {
  queue_.clear();
  if (running_ && cancel_) cancel_->store(true);
}

void BackgroundTask::waitForFinished() {
  queue_.clear();
  watcher_.waitForFinished();
  if (running_) onWorkerDone();
}

void BackgroundTask::onWorkerDone() {
  if (!running_) return;
  running_ = false;
  const QString title = title_;
  if (wasCancelled_ || (cancel_ && cancel_->load() && !error_)) {
    // A job that noticed the cancel only at its very end still counts as cancelled.
    emit cancelled(title);
  } else if (error_) {
    emit failed(title, error_);
  } else {
    if (apply_) {
      try {
        apply_();
      } catch (...) {
        emit failed(title, std::current_exception());
        apply_ = nullptr;
        next();
        return;
      }
    }
    emit succeeded(title);
  }
  next();
}

void BackgroundTask::next() {
  apply_ = nullptr;
  error_ = nullptr;
  emit finished();
  if (running_) return;  // a slot of finished() may already have started the next job
  if (queue_.empty()) {
    emit idle();
    return;
  }
  auto [title, job] = std::move(queue_.front());
  queue_.pop_front();
  launch(title, std::move(job));
}

}  // namespace powdertwin::gui
