/// @file
/// Where the closed loop's samples go: the concept sim::LogSink and the built-in sinks. RunClosedLoop calls a
/// sink's Begin once before the first sample, OnSample once per control sample (noexcept) and End once with the
/// run's final status; the caller keeps the sink and reads its result afterwards.
///
/// | sink | keeps | memory of a 200 s, 1 kHz run (docs/architecture.md) |
/// |---|---|---|
/// | FullLog | every SimOptions::log_every-th row (the default sink, RunResult::log) | O(N) |
/// | DecimatedLog | every N-th row | O(N / every) |
/// | StreamingCsvLog | nothing: writes trajectory.csv rows to a std::ostream as they come | a 64 KiB buffer |
/// | metrics::OnlineMetricsSink (metrics/online.hpp) | the tracking, observer and thrust metrics, online | O(1) |
/// | TeeSink | two sinks fed the same samples | theirs |
///
/// FullLog, DecimatedLog and OnlineMetricsSink do not allocate per sample (the row vectors are reserved in Begin).
#pragma once

#include <concepts>
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::sim {

/// What a sink learns before the first sample.
struct RunInfo {
  double dt{0.0};                ///< control period Δt (s)
  long n_periods{0};             ///< N = t_end/Δt (a whole number, sim::CheckRunLength): samples k = 0 … N
  const SimOptions& options;     ///< the run's options (FullLog takes its stride, log_every, from here)
  const Matrix6& mass_matrix;    ///< the vehicle's M (for the disturbance error as a force)
  int n_thrusters{0};            ///< thrusters of the layout (the columns u1…un of trajectory.csv)
};

/// One control sample as a sink sees it, valid for the duration of the OnSample call.
struct SampleView {
  long k{0};                             ///< sample index, t = k·Δt
  const LogRow& row;                     ///< everything a log row holds (row.q only for a sink that reads it:
                                         ///< sim::ReadsQuaternion; otherwise LogRow's default)
  const signals::ControlInput& input;    ///< what the controller received: measurement, reference, estimate (with
                                         ///< the loop's v̂_f-derivative feed applied)
  const Vector6* sliding_variable{nullptr};  ///< the controller's sliding variable after this sample's Compute
                                             ///< (control::SlidingVariable: FSTSMC s_k, STISMC σ_k), or nullptr
};

/// A log sink: `Begin(info)` before the first sample (may allocate, may throw), `OnSample(view)` once per control
/// sample and `End(status)` once after the run, both noexcept.
template <class S>
concept LogSink = requires(S& s, const RunInfo& info, const SampleView& view, const RunStatus& status) {
  s.Begin(info);
  { s.OnSample(view) } noexcept;
  { s.End(status) } noexcept;
};

/// Whether the loop must fill SampleView::row.q (the attitude quaternion, three sin/cos pairs per sample with the
/// Euler attitude) for `sink`, asked once after Begin: a sink that never reads q says so with a `static constexpr
/// bool kReadsQuaternion = false` member, one that knows only after Begin with a `reads_quaternion()` member;
/// any other sink gets q (the safe default).
template <class S>
[[nodiscard]] constexpr bool ReadsQuaternion(const S& sink) noexcept {
  if constexpr (requires { S::kReadsQuaternion; }) {
    return S::kReadsQuaternion;
  } else if constexpr (requires { { sink.reads_quaternion() } -> std::same_as<bool>; }) {
    return sink.reads_quaternion();
  } else {
    return true;
  }
}

/// Every `every`-th control sample (k = 0, every, 2·every, …) as a LogRow, in a vector reserved in Begin
/// (N/every + 1 rows) and backed by transparent huge pages where available.
class DecimatedLog {
 public:
  /// @throws InputError ("DecimatedLog.every") for every < 1.
  explicit DecimatedLog(int every);

  /// Clears the rows and reserves them for the whole run.
  void Begin(const RunInfo& info);
  void OnSample(const SampleView& view) noexcept {
    if (view.k % every_ == 0) rows_.push_back(view.row);  // reserved: no allocation
  }
  void End(const RunStatus& /*status*/) noexcept {}

  [[nodiscard]] int every() const noexcept { return every_; }
  [[nodiscard]] const std::vector<LogRow>& rows() const noexcept { return rows_; }
  /// Moves the rows out (the sink is empty afterwards).
  [[nodiscard]] std::vector<LogRow> TakeRows() noexcept { return std::move(rows_); }

 protected:
  void set_every(int every) noexcept { every_ = every; }

 private:
  int every_;
  std::vector<LogRow> rows_;
};

/// The default sink, what RunResult::log holds: every SimOptions::log_every-th sample (every sample by default),
/// exactly the log the loop kept before sinks existed.
class FullLog : public DecimatedLog {
 public:
  FullLog() : DecimatedLog(1) {}
  /// Takes the stride from info.options.log_every, then reserves as DecimatedLog does.
  void Begin(const RunInfo& info);
};

/// Writes the rows of trajectory.csv (the columns of io::TrajectoryCsv, the same formatter, with the quaternion
/// columns when RunInfo::options.attitude is kQuaternion) to `out` as they come:
/// the header in Begin, every `every`-th sample, and in End the last sample if it was not on the stride, so that
/// the output equals io::TrajectoryCsv(FullLog rows, every) byte for byte. Memory is bounded: rows are formatted
/// into a buffer that is written out whenever it exceeds 64 KiB, and at End. OnSample is noexcept; a failed write
/// (or a formatting exception) stops the output and is reported by ok().
class StreamingCsvLog {
 public:
  /// `sliding`: add the columns s_1…s_6 of the controller's sliding variable (SampleView::sliding_variable; NaN
  /// for a controller without one). @throws InputError ("StreamingCsvLog.every") for every < 1.
  explicit StreamingCsvLog(std::ostream& out, int every = 1, bool sliding = false);

  void Begin(const RunInfo& info);
  void OnSample(const SampleView& view) noexcept;
  void End(const RunStatus& status) noexcept;

  /// Whether the q columns are written (the run integrates a quaternion; known after Begin): ReadsQuaternion.
  [[nodiscard]] bool reads_quaternion() const noexcept { return quaternion_; }
  /// False once a write to the stream failed.
  [[nodiscard]] bool ok() const noexcept { return ok_; }
  [[nodiscard]] long rows_written() const noexcept { return rows_written_; }

 private:
  void Flush() noexcept;

  std::ostream* out_;
  int every_;
  bool sliding_{false};
  std::string buffer_;
  LogRow last_;
  Vector6 last_s_{Vector6::Zero()};  ///< the sliding variable of last_ (when sliding_)
  bool quaternion_{false};  ///< the run integrates a quaternion: the q columns are written
  bool last_written_{true};
  bool ok_{true};
  long rows_written_{0};
};

/// Feeds every call to two sinks, `first` then `second` (e.g. a FullLog and an OnlineMetricsSink of one run).
template <LogSink A, LogSink B>
class TeeSink {
 public:
  TeeSink(A& first, B& second) noexcept : first_(&first), second_(&second) {}
  void Begin(const RunInfo& info) {
    first_->Begin(info);
    second_->Begin(info);
  }
  void OnSample(const SampleView& view) noexcept {
    first_->OnSample(view);
    second_->OnSample(view);
  }
  void End(const RunStatus& status) noexcept {
    first_->End(status);
    second_->End(status);
  }
  /// q is filled when either sink reads it.
  [[nodiscard]] bool reads_quaternion() const noexcept {
    return ReadsQuaternion(*first_) || ReadsQuaternion(*second_);
  }

 private:
  A* first_;
  B* second_;
};

/// A non-owning, type-erased reference to any LogSink: lets a caller that picks the controller and observer at run
/// time (registry::RunClosedLoop) pass a sink through one non-template boundary. One indirect call per sample.
class SinkRef {
 public:
  template <LogSink S>
    requires(!std::same_as<S, SinkRef>)
  explicit SinkRef(S& sink) noexcept
      : sink_(&sink),
        begin_([](void* p, const RunInfo& info) { static_cast<S*>(p)->Begin(info); }),
        on_sample_([](void* p, const SampleView& view) noexcept { static_cast<S*>(p)->OnSample(view); }),
        end_([](void* p, const RunStatus& status) noexcept { static_cast<S*>(p)->End(status); }),
        reads_quaternion_([](const void* p) noexcept { return ReadsQuaternion(*static_cast<const S*>(p)); }) {}
  void Begin(const RunInfo& info) { begin_(sink_, info); }
  void OnSample(const SampleView& view) noexcept { on_sample_(sink_, view); }
  void End(const RunStatus& status) noexcept { end_(sink_, status); }
  /// The referenced sink's ReadsQuaternion.
  [[nodiscard]] bool reads_quaternion() const noexcept { return reads_quaternion_(sink_); }

 private:
  void* sink_;
  void (*begin_)(void*, const RunInfo&);
  void (*on_sample_)(void*, const SampleView&) noexcept;
  void (*end_)(void*, const RunStatus&) noexcept;
  bool (*reads_quaternion_)(const void*) noexcept;
};

/// The header line of trajectory.csv (with its newline): t, η, η_d, e, v_r, v_f, v̂_f, τ_MD, τ̂_MD, τ_cmd,
/// τ_applied, u1…un (n = n_thrusters), saturated_mask, then with `quaternion` (the run's AttitudeKind::kQuaternion)
/// q_w, q_x, q_y, q_z, then with `sliding` the controller's sliding variable s_1…s_6. Every angular quantity is in
/// degrees (angles deg, rates deg/s, accelerations deg/s², the suffix _deg, _deg_s, _deg_s2 on the name); the rest
/// SI (docs/outputs.md). io::TrajectoryCsv and StreamingCsvLog both use it.
void AppendCsvHeader(std::string* out, int n_thrusters, bool quaternion = false, bool sliding = false);
/// One row of trajectory.csv (with its newline), in the columns of AppendCsvHeader, numbers as {:.10g}; `sliding`
/// (or nullptr for no such columns) the sliding variable's six values (rotational ones converted to degrees).
void AppendCsvRow(const LogRow& row, std::string* out, bool quaternion = false, const Vector6* sliding = nullptr);

namespace detail {

/// Asks the kernel to back [data, data + bytes) with transparent huge pages (madvise(MADV_HUGEPAGE) on the 2 MiB
/// aligned interior; Linux only, elsewhere nothing). A hint: errors are ignored, the memory is the same either way.
/// The per-sample log of a long run is ~90 MB written once into fresh memory; on 4 KiB pages its page faults
/// cost more than the simulation itself (benchmarks/README.md).
void AdviseHugePages(void* data, std::size_t bytes) noexcept;

}  // namespace detail

static_assert(LogSink<DecimatedLog> && LogSink<FullLog> && LogSink<StreamingCsvLog>);
static_assert(LogSink<TeeSink<FullLog, DecimatedLog>>);

}  // namespace uuvsmc::sim
