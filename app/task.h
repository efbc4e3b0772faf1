#pragma once
// Long work off the main thread: a task object with run(), a cancel flag, progress, and a
// finished signal that always arrives on the main thread (the receivers live there and the
// connection is queued). The GUI never waits on a task and never spins an event loop.

#include <QObject>
#include <QString>

#include <atomic>

namespace ridescope {

class Task : public QObject {
  Q_OBJECT
 public:
  explicit Task(QString description, QObject* parent = nullptr);

  const QString& description() const { return description_; }

  // Asks the task to stop at its next progress point; safe from any thread.
  void cancel() { canceled_.store(true); }
  bool isCanceled() const { return canceled_.load(); }

  // Starts run() on the global thread pool. The task deletes itself after `finished`.
  void start();

 Q_SIGNALS:
  void progressChanged(double fraction);  // 0…1
  // ok == false: `error` says why (empty when canceled).
  void finished(bool ok, const QString& error);

 protected:
  // The work. Report progress with setProgress(); return false with an error text (or on
  // cancel) when nothing usable came out. Runs on a worker thread.
  virtual bool run(QString& error) = 0;

  // Emits progress (throttled to steps of 1 %); returns false once the task is canceled.
  bool setProgress(double fraction);

 private:
  void execute();

  QString description_;
  std::atomic<bool> canceled_{false};
  std::atomic<int> last_percent_{-1};
};

}  // namespace ridescope
