#include "uuvsmc/campaign/envelope.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::campaign {

void EnvelopeSink::Begin(const sim::RunInfo& info) {
  n_periods_ = info.n_periods > 0 ? info.n_periods : 1;
  buckets_ = EnvelopeBucketCount(n_periods_);
  max_.assign(6 * static_cast<std::size_t>(buckets_), 0.0);
}

std::vector<float> EnvelopeSink::Series() const {
  std::vector<float> out(max_.size());
  const auto m = static_cast<std::size_t>(buckets_);
  for (std::size_t i = 0; i < max_.size(); ++i) {
    // The largest |e| in rad, then in deg: x ↦ x·180/π is monotone in floating point, so this is the largest of
    // the converted values (the unit of trajectory.csv's e_phi_deg …).
    const double v = i / m >= 3 ? max_[i] * (180.0 / std::numbers::pi) : max_[i];
    out[i] = static_cast<float>(v);
  }
  return out;
}

double SelectQuantile(std::vector<double>& values, double p) {
  if (values.empty()) return std::nan("");
  const double h = static_cast<double>(values.size() - 1) * p;
  const auto f = static_cast<std::size_t>(std::floor(h));
  const auto nth = values.begin() + static_cast<std::ptrdiff_t>(f);
  std::nth_element(values.begin(), nth, values.end());
  const double lo = *nth;
  if (f + 1 >= values.size()) return lo;
  const double hi = *std::min_element(nth + 1, values.end());  // x_{f+1}: the smallest of those above x_f
  return lo + (h - static_cast<double>(f)) * (hi - lo);
}

Envelope ComputeEnvelope(const std::vector<std::vector<float>>& series, long buckets, double t_end) {
  if (series.empty() || buckets < 1) throw std::invalid_argument("an envelope needs at least one series");
  const std::size_t width = 6 * static_cast<std::size_t>(buckets);
  for (const std::vector<float>& s : series) {
    if (s.size() != width) {
      throw std::invalid_argument(fmt::format("a series of {} values (6 DOF x {} buckets), not {}", width, buckets,
                                              s.size()));
    }
  }
  Envelope e;
  e.buckets = buckets;
  e.t_end = t_end;
  e.samples = static_cast<std::int64_t>(series.size());
  e.stats.resize(width);
  std::vector<double> column(series.size());
  for (std::size_t i = 0; i < width; ++i) {
    for (std::size_t s = 0; s < series.size(); ++s) column[s] = static_cast<double>(series[s][i]);
    const auto [lo, hi] = std::minmax_element(column.begin(), column.end());
    const double min = *lo, max = *hi;
    const double p5 = SelectQuantile(column, 0.05);
    const double p50 = SelectQuantile(column, 0.5);
    const double p95 = SelectQuantile(column, 0.95);
    e.stats[i] = {min, p5, p50, p95, max};
  }
  return e;
}

std::string EnvelopeCsv(const Envelope& e) {
  std::string out = "t,t_from,t_to";
  for (const char* d : kDofNames) {
    for (const char* q : {"min", "p5", "p50", "p95", "max", "nominal"}) out += fmt::format(",{}_{}", d, q);
  }
  out += "\n";
  const auto m = static_cast<std::size_t>(e.buckets);
  // A number in shortest round-trip form, an empty cell for NaN; `comma` before it unless it is the first.
  const auto number = [&out](double x, bool comma) {
    if (comma) out.push_back(',');
    if (std::isfinite(x)) fmt::format_to(std::back_inserter(out), "{}", x);
  };
  for (std::size_t j = 0; j < m; ++j) {
    number(e.t_end * (static_cast<double>(j) + 0.5) / static_cast<double>(m), false);
    number(e.t_end * static_cast<double>(j) / static_cast<double>(m), true);
    number(e.t_end * static_cast<double>(j + 1) / static_cast<double>(m), true);
    for (std::size_t d = 0; d < 6; ++d) {
      for (const double v : e.stats[d * m + j]) number(v, true);
      number(e.nominal.size() == 6 * m ? static_cast<double>(e.nominal[d * m + j]) : std::nan(""), true);
    }
    out.push_back('\n');
  }
  return out;
}

std::string EncodeSeries(const std::vector<float>& series) {
  std::string blob(4 * series.size(), '\0');
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto bits = std::bit_cast<std::uint32_t>(series[i]);
    for (std::size_t b = 0; b < 4; ++b) blob[4 * i + b] = static_cast<char>((bits >> (8 * b)) & 0xffu);
  }
  return blob;
}

std::vector<float> DecodeSeries(std::string_view blob) {
  if (blob.size() % 4 != 0) throw std::invalid_argument("a series BLOB of whole float32 values");
  std::vector<float> out(blob.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::uint32_t bits = 0;
    for (std::size_t b = 0; b < 4; ++b) {
      bits |= static_cast<std::uint32_t>(static_cast<unsigned char>(blob[4 * i + b])) << (8 * b);
    }
    out[i] = std::bit_cast<float>(bits);
  }
  return out;
}

}  // namespace uuvsmc::campaign
