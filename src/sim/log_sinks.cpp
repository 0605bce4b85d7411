// The non-template parts of the log sinks: reservation, the trajectory.csv formatter, the streaming writer.
#include "uuvsmc/sim/log_sinks.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <iterator>
#include <ostream>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::sim {
namespace {

/// Written out once the buffer holds this much (a row is ~1.2 kB).
constexpr std::size_t kCsvFlushBytes = std::size_t{64} << 10;

void AppendAngles(std::string* line, const Vector6& v) {
  for (int i = 0; i < 6; ++i) {
    const double x = i < 3 ? v[i] : RadToDeg(v[i]);
    fmt::format_to(std::back_inserter(*line), ",{:.10g}", x);
  }
}
void AppendSi(std::string* line, const auto& v) {
  for (int i = 0; i < v.size(); ++i) fmt::format_to(std::back_inserter(*line), ",{:.10g}", v[i]);
}

}  // namespace

DecimatedLog::DecimatedLog(int every) : every_(every) {
  if (every < 1) throw InputError("DecimatedLog.every", std::to_string(every), "an integer >= 1");
}

void DecimatedLog::Begin(const RunInfo& info) {
  const long rows = info.n_periods / every_ + 1;
  if (rows > kMaxLogRows) {
    throw InputError("scenario.t_end", FormatValue(info.dt * static_cast<double>(info.n_periods)),
                     fmt::format("a horizon whose log fits: at most {} logged rows ({} here, {:.3g} GB); run without "
                                 "the full log (simulate without --out, or a streaming sink)",
                                 kMaxLogRows, rows, static_cast<double>(rows) * sizeof(LogRow) * 1e-9));
  }
  rows_.clear();
  rows_.reserve(static_cast<std::size_t>(info.n_periods / every_ + 1));
  detail::AdviseHugePages(rows_.data(), rows_.capacity() * sizeof(LogRow));
}

void FullLog::Begin(const RunInfo& info) {
  set_every(info.options.log_every);
  DecimatedLog::Begin(info);
}

void AppendCsvHeader(std::string* out, int n_thrusters) {
  const char* dof[6] = {"x", "y", "z", "phi_deg", "theta_deg", "psi_deg"};
  const char* vel[6] = {"u", "v", "w", "p", "q", "r"};
  const char* wrench[6] = {"X", "Y", "Z", "K", "M", "N"};
  *out += "t";
  for (const char* d : dof) *out += fmt::format(",{}", d);
  for (const char* d : dof) *out += fmt::format(",{}_d", d);
  for (const char* d : dof) *out += fmt::format(",e_{}", d);
  for (const char* v : vel) *out += fmt::format(",{}", v);
  for (int i = 0; i < 6; ++i) *out += fmt::format(",v_f_{}", i + 1);
  for (int i = 0; i < 6; ++i) *out += fmt::format(",v_f_hat_{}", i + 1);
  for (int i = 0; i < 6; ++i) *out += fmt::format(",tau_md_{}", i + 1);
  for (int i = 0; i < 6; ++i) *out += fmt::format(",tau_md_hat_{}", i + 1);
  for (const char* w : wrench) *out += fmt::format(",tau_cmd_{}", w);
  for (const char* w : wrench) *out += fmt::format(",tau_{}", w);
  for (int i = 0; i < n_thrusters; ++i) *out += fmt::format(",u{}", i + 1);
  *out += ",saturated_mask\n";
}

void AppendCsvRow(const LogRow& r, std::string* out) {
  fmt::format_to(std::back_inserter(*out), "{:.10g}", r.t);
  AppendAngles(out, r.eta);
  AppendAngles(out, r.eta_d);
  AppendAngles(out, r.error);
  AppendSi(out, r.v_r);
  AppendSi(out, r.v_f);
  AppendSi(out, r.v_f_hat);
  AppendSi(out, r.tau_md);
  AppendSi(out, r.tau_md_hat);
  AppendSi(out, r.tau_command);
  AppendSi(out, r.tau_applied);
  AppendSi(out, r.u);
  fmt::format_to(std::back_inserter(*out), ",{}\n", static_cast<int>(r.saturated_mask));
}

StreamingCsvLog::StreamingCsvLog(std::ostream& out, int every) : out_(&out), every_(every) {
  if (every < 1) throw InputError("StreamingCsvLog.every", std::to_string(every), "an integer >= 1");
}

void StreamingCsvLog::Begin(const RunInfo& info) {
  buffer_.clear();
  buffer_.reserve(kCsvFlushBytes + 4096);
  last_written_ = true;
  ok_ = static_cast<bool>(*out_);
  rows_written_ = 0;
  AppendCsvHeader(&buffer_, info.n_thrusters);
}

void StreamingCsvLog::OnSample(const SampleView& view) noexcept {
  if (!ok_) return;
  last_ = view.row;
  last_written_ = view.k % every_ == 0;
  if (!last_written_) return;
  try {
    AppendCsvRow(view.row, &buffer_);
    ++rows_written_;
  } catch (...) {  // fmt or std::string out of memory
    ok_ = false;
    return;
  }
  if (buffer_.size() >= kCsvFlushBytes) Flush();
}

void StreamingCsvLog::End(const RunStatus& /*status*/) noexcept {
  if (ok_ && !last_written_) {
    try {
      AppendCsvRow(last_, &buffer_);
      ++rows_written_;
      last_written_ = true;
    } catch (...) {
      ok_ = false;
    }
  }
  Flush();
  if (ok_) {
    try {
      out_->flush();
      ok_ = static_cast<bool>(*out_);
    } catch (...) {
      ok_ = false;
    }
  }
}

void StreamingCsvLog::Flush() noexcept {
  if (ok_ && !buffer_.empty()) {
    try {
      out_->write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
      ok_ = static_cast<bool>(*out_);
    } catch (...) {  // a stream with exceptions enabled
      ok_ = false;
    }
  }
  buffer_.clear();
}

namespace detail {

void AdviseHugePages(void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;  // 2 MiB, the x86-64 and arm64 THP size
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (data == nullptr || last <= first) return;
  // A hint; the result is deliberately ignored (EINVAL without THP support, and the log works either way).
  static_cast<void>(::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE));
#else
  static_cast<void>(data);
  static_cast<void>(bytes);
#endif
}

}  // namespace detail
}  // namespace uuvsmc::sim
