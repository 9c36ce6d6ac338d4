#pragma once
// How long work (tuning, cross-validation) reports progress and is cancelled.
// The tuner calls report() from the thread it runs on; the CLI draws a bar on
// stderr, the GUI forwards to its main thread. Any thread may cancel.

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace stepfis::tuning {

class ProgressSink {
 public:
  ProgressSink() = default;
  ProgressSink(const ProgressSink&) = delete;
  ProgressSink& operator=(const ProgressSink&) = delete;
  virtual ~ProgressSink() = default;

  // fraction in [0, 1] of the whole job; objective: best value so far (NaN if none yet).
  virtual void report(double fraction, std::string_view message, double objective) = 0;

  void requestCancel() noexcept { cancel_.store(true, std::memory_order_relaxed); }
  [[nodiscard]] virtual bool cancelled() const noexcept { return cancel_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancel_{false};
};

// Reports nothing; still cancellable.
class NullProgress final : public ProgressSink {
 public:
  void report(double, std::string_view, double) override {}
};

// Forwards to a std::function (handy in tests and in the GUI's worker).
class CallbackProgress final : public ProgressSink {
 public:
  using Callback = std::function<void(double fraction, std::string_view message, double objective)>;
  explicit CallbackProgress(Callback callback) : callback_(std::move(callback)) {}
  void report(double fraction, std::string_view message, double objective) override {
    if (callback_) callback_(fraction, message, objective);
  }

 private:
  Callback callback_;
};

// Maps a sub-task's [0, 1] onto [begin, end] of a parent's range and prefixes
// its messages, so nested work (cross-validation folds) reports one bar.
class SubProgress final : public ProgressSink {
 public:
  SubProgress(ProgressSink& parent, double begin, double end, std::string prefix)
      : parent_(parent), begin_(begin), end_(end), prefix_(std::move(prefix)) {}
  void report(double fraction, std::string_view message, double objective) override {
    parent_.report(begin_ + (end_ - begin_) * fraction, prefix_ + std::string(message), objective);
  }
  // Cancelling the parent cancels the sub-task too.
  [[nodiscard]] bool cancelled() const noexcept override { return ProgressSink::cancelled() || parent_.cancelled(); }

 private:
  ProgressSink& parent_;
  double begin_;
  double end_;
  std::string prefix_;
};

// Parallel sub-tasks (the ensemble's members on several threads) reporting
// one bar: slot k's fraction is one of `count` equal shares of [begin, end]
// of the parent's range; the parent sees their mean. Reports from any thread
// are forwarded one at a time (under a lock) and at most every 100 ms (except
// a slot's last), so a parent that is not thread-safe (the CLI's bar, the
// GUI's forwarding) is never called concurrently.
class ParallelProgress {
 public:
  ParallelProgress(ProgressSink& parent, double begin, double end, int count)
      : parent_(parent), begin_(begin), end_(end), fractions_(static_cast<std::size_t>(count > 0 ? count : 1), 0.0) {
    for (int k = 0; k < count; ++k) slots_.emplace_back(*this, k);
  }
  ParallelProgress(const ParallelProgress&) = delete;
  ParallelProgress& operator=(const ParallelProgress&) = delete;

  // The sink sub-task k reports to; `prefix` starts its messages.
  ProgressSink& slot(int k, std::string prefix) {
    Slot& s = slots_[static_cast<std::size_t>(k)];
    s.prefix = std::move(prefix);
    return s;
  }

 private:
  class Slot final : public ProgressSink {
   public:
    Slot(ParallelProgress& owner, int index) : owner_(owner), index_(index) {}
    void report(double fraction, std::string_view message, double objective) override {
      owner_.forward(index_, fraction, prefix + std::string(message), objective);
    }
    [[nodiscard]] bool cancelled() const noexcept override { return ProgressSink::cancelled() || owner_.parent_.cancelled(); }
    std::string prefix;

   private:
    ParallelProgress& owner_;
    int index_;
  };

  void forward(int k, double fraction, const std::string& message, double objective) {
    const std::lock_guard lock(mutex_);
    fractions_[static_cast<std::size_t>(k)] = fraction;
    const auto now = std::chrono::steady_clock::now();
    if (fraction < 1.0 && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    double sum = 0.0;
    for (double f : fractions_) sum += f;
    parent_.report(begin_ + (end_ - begin_) * sum / static_cast<double>(fractions_.size()), message, objective);
  }

  ProgressSink& parent_;
  double begin_;
  double end_;
  std::vector<double> fractions_;
  std::deque<Slot> slots_;  // stable addresses
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace stepfis::tuning
