// The tracking-error envelope of a campaign (campaign/envelope.hpp, docs/campaigns.md "Envelope"): the selection
// quantile against a hand-computed example and against the sort-based campaign::Quantile on random data (bit for
// bit); the sink's buckets against hand-counted bucket contents, its NaN, its units and that it allocates nothing
// per sample; a small campaign's stored series against the full logs of the same samples (an independent run
// path), its envelope.csv against the envelope recomputed here from the stored series by sorting, ok samples only
// (invalid ones have no series), and its nominal column against the base experiment's full log; a damaged series is refused naming the store.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/campaign/campaign.hpp"
#include "uuvsmc/campaign/envelope.hpp"
#include "uuvsmc/campaign/sample.hpp"
#include "uuvsmc/campaign/sampling.hpp"
#include "uuvsmc/campaign/spec.hpp"
#include "uuvsmc/campaign/store.hpp"
#include "uuvsmc/core/status.hpp"

// Last: the counting allocator of this executable (after every header that declares the C allocation functions).
#define UUVSMC_DEFINE_COUNTING_NEW
#include "counting_new.hpp"

namespace uc = uuvsmc::campaign;
namespace fs = std::filesystem;
using uuvsmc::test::ReadAll;
using uuvsmc::test::ScratchDir;

namespace {

/// The largest |e_i| (m; deg for the angles) per bucket of a 1500-period run's full log, M = 200 buckets, sample k
/// in bucket min(199, 200k/1500): the envelope's value recomputed here from the log, DOF-major (docs/campaigns.md).
template <class Log>
std::vector<double> BucketMaxima(const Log& log) {
  std::vector<double> largest(1200, 0.0);
  for (std::size_t k = 0; k < log.size(); ++k) {
    const std::size_t j = std::min<std::size_t>(199, 200 * k / 1500);
    for (std::size_t i = 0; i < 6; ++i) {
      const double unit = i >= 3 ? 180.0 / std::numbers::pi : 1.0;
      largest[i * 200 + j] = std::max(largest[i * 200 + j], std::abs(log[k].error[static_cast<int>(i)]) * unit);
    }
  }
  return largest;
}

/// 12 samples of paper-s1 (1.5 s at 1 kHz, RK4, no observer); the plant's mass factor uniform in (−0.5, 1.5), so
/// about a quarter of the samples are invalid (a factor ≤ 0) and have no series.
const char* const kCampaign = R"(campaign:
  name: envelope
  base: { scenario: paper-s1, controller: fstsmc, observer: none, integrator: rk4, t_end: 1.5 }
  samples: 12
  seed: 5
  vary:
    plant.mass: { uniform: [-0.5, 1.5] }
    eta0[5]: { uniform: [-30, 30] }
  record: [rmse, status, envelope]
)";

/// Feeds `sink` the samples k = 0 … n with error_i(k) = f(k, i) (the rest of the row zero).
template <class F>
void Feed(uc::EnvelopeSink& sink, long n, F f) {
  const uuvsmc::sim::SimOptions options;
  const uuvsmc::Matrix6 m = uuvsmc::Matrix6::Identity();
  sink.Begin(uuvsmc::sim::RunInfo{0.01, n, options, m, 8});
  uuvsmc::sim::LogRow row;
  const uuvsmc::signals::ControlInput input;
  for (long k = 0; k <= n; ++k) {
    for (int i = 0; i < 6; ++i) row.error[i] = f(k, i);
    sink.OnSample(uuvsmc::sim::SampleView{k, row, input, nullptr});
  }
  sink.End(uuvsmc::sim::RunStatus{});
}

/// Type 7 of the values, sorted here (the test's own implementation).
double SortedType7(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = static_cast<double>(v.size() - 1) * p;
  const double f = std::floor(h);
  const auto i = static_cast<std::size_t>(f);
  return i + 1 < v.size() ? v[i] + (h - f) * (v[i + 1] - v[i]) : v[i];
}

/// The numeric cells of a CSV (header skipped), row by row; an empty cell is NaN.
std::vector<std::vector<double>> ReadCsv(const std::string& text, std::vector<std::string>* header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header->push_back(cell);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) {
      r.push_back(cell.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(cell));
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

BOOST_AUTO_TEST_CASE(select_quantile_matches_a_hand_computed_example) {
  // Sorted 10, 20, 30, 40, 50 (n = 5), given unsorted: h = 4p.
  //   P5: h = 0.2, 10 + 0.2·(20 − 10) = 12;  P50: h = 2, 30;  P95: h = 3.8, 40 + 0.8·(50 − 40) = 48;  P100: 50.
  const std::vector<double> v{40, 10, 50, 30, 20};
  const auto q = [&](double p) {
    std::vector<double> copy = v;
    return uc::SelectQuantile(copy, p);
  };
  BOOST_TEST(q(0.05) == 12.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(q(0.5) == 30.0);
  BOOST_TEST(q(0.95) == 48.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(q(0.0) == 10.0);
  BOOST_TEST(q(1.0) == 50.0);
  // Ties and one value: 1, 1, 2, 3 → P50 at h = 1.5: 1 + 0.5·(2 − 1) = 1.5; a single value is every quantile.
  std::vector<double> ties{3, 1, 2, 1};
  BOOST_TEST(uc::SelectQuantile(ties, 0.5) == 1.5);
  std::vector<double> one{7.25};
  BOOST_TEST(uc::SelectQuantile(one, 0.05) == 7.25);
  std::vector<double> none;
  BOOST_TEST(std::isnan(uc::SelectQuantile(none, 0.5)));
}

BOOST_AUTO_TEST_CASE(select_quantile_equals_the_sorted_quantile_on_random_data) {
  std::mt19937_64 rng(20240241);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::uniform_int_distribution<int> small(0, 4);  // many ties
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(rng() % 301);
    std::vector<double> v(n);
    for (double& x : v) x = trial % 3 == 0 ? static_cast<double>(small(rng)) : u(rng);
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (const double p : {0.0, 0.05, 0.25, 0.5, 0.75, 0.95, 1.0, std::uniform_real_distribution<double>(0, 1)(rng)}) {
      std::vector<double> copy = v;
      const double selected = uc::SelectQuantile(copy, p);
      BOOST_TEST_CONTEXT("n = " << n << ", p = " << p) {
        BOOST_TEST(selected == uc::Quantile(sorted, p));  // bit for bit: the same formula on the same two values
        BOOST_TEST(selected == SortedType7(v, p));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(the_sink_keeps_the_largest_error_of_each_bucket) {
  // N = 1000 periods, M = 200 buckets: bucket j holds the samples 5j … 5j + 4, and the last one also k = 1000.
  // e_i(k) = ±(k mod 7 + i) (sign alternating) and 1 rad more at k = 1000: bucket j's largest |e_i| counted by hand.
  uc::EnvelopeSink sink;
  const auto e = [](long k, int i) {
    const double a = static_cast<double>(k % 7 + i) + (k == 1000 ? 1.0 : 0.0);
    return k % 2 == 0 ? a : -a;
  };
  Feed(sink, 1000, e);
  BOOST_REQUIRE(sink.buckets() == 200);
  const std::vector<float> s = sink.Series();
  BOOST_REQUIRE(s.size() == 1200u);
  for (long j = 0; j < 200; ++j) {
    for (int i = 0; i < 6; ++i) {
      double largest = 0.0;
      const long last = j == 199 ? 1000 : 5 * j + 4;
      for (long k = 5 * j; k <= last; ++k) largest = std::max(largest, std::abs(e(k, i)));
      const double unit = i >= 3 ? 180.0 / std::numbers::pi : 1.0;  // deg for φ, θ, ψ
      BOOST_TEST(s[static_cast<std::size_t>(i * 200 + j)] == static_cast<float>(largest * unit));
    }
  }
  // The last bucket holds k = 1000: |e_0(1000)| = 1000 mod 7 + 0 + 1 = 7 (6 + 1), above the rest of that bucket.
  BOOST_TEST(s[199] == 7.0f);
  // N = 150 < 200: one bucket per period (M = 150), the last with k = 149 and 150.
  uc::EnvelopeSink few;
  Feed(few, 150, [](long k, int) { return static_cast<double>(k); });
  BOOST_REQUIRE(few.buckets() == 150);
  const std::vector<float> f = few.Series();
  BOOST_TEST(f[0] == 0.0f);
  BOOST_TEST(f[148] == 148.0f);
  BOOST_TEST(f[149] == 150.0f);
  // N = 450 (no whole samples per bucket): every sample lands in exactly one bucket, each bucket holds 2 or 3.
  std::vector<int> count(200, 0);
  for (long k = 0; k <= 450; ++k) ++count[static_cast<std::size_t>(uc::EnvelopeBucket(k, 450, 200))];
  for (int j = 0; j < 199; ++j) BOOST_TEST((count[static_cast<std::size_t>(j)] == 2 || count[static_cast<std::size_t>(j)] == 3));
  BOOST_TEST(std::accumulate(count.begin(), count.end(), 0) == 451);
  // A NaN error makes its bucket NaN, whatever comes after it in the bucket; the other buckets keep their maxima.
  uc::EnvelopeSink nan;
  Feed(nan, 1000, [](long k, int) { return k == 11 ? std::nan("") : 1.0; });
  const std::vector<float> n = nan.Series();
  BOOST_TEST(std::isnan(n[2]));  // bucket 2 holds k = 10 … 14
  BOOST_TEST(n[1] == 1.0f);
  BOOST_TEST(n[3] == 1.0f);
}

BOOST_AUTO_TEST_CASE(the_sink_allocates_nothing_per_sample) {
  uc::EnvelopeSink sink;
  const uuvsmc::sim::SimOptions options;
  const uuvsmc::Matrix6 m = uuvsmc::Matrix6::Identity();
  sink.Begin(uuvsmc::sim::RunInfo{0.001, 100000, options, m, 8});
  uuvsmc::sim::LogRow row;
  const uuvsmc::signals::ControlInput input;
  const long before = uuvsmc::test::AllocationCount();
  for (long k = 0; k <= 100000; ++k) {
    row.error.setConstant(static_cast<double>(k % 13));
    sink.OnSample(uuvsmc::sim::SampleView{k, row, input, nullptr});
  }
  BOOST_TEST(uuvsmc::test::AllocationCount() == before);
}

BOOST_AUTO_TEST_CASE(series_round_trip_through_their_blob) {
  const std::vector<float> v{0.0f, -1.5f, 3.25e-7f, std::numeric_limits<float>::max(), 1.0f / 3.0f};
  const std::string blob = uc::EncodeSeries(v);
  BOOST_TEST(blob.size() == 20u);
  BOOST_TEST(static_cast<unsigned char>(blob[7]) == 0xbfu);  // -1.5f = 0xbfc00000, little-endian: last byte 0xbf
  BOOST_TEST(uc::DecodeSeries(blob) == v);
  BOOST_CHECK_THROW(static_cast<void>(uc::DecodeSeries(blob.substr(0, 7))), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_campaign_envelope_is_that_of_its_stored_series, *boost::unit_test::label("slow")) {
  ScratchDir dir("campaign_envelope");
  const uc::CampaignSpec spec = uc::ParseCampaignYaml(kCampaign, "test", {});
  uc::CampaignOptions options;
  options.out = dir.path() / "out";
  options.threads = 2;
  const uc::CampaignOutcome outcome = uc::RunCampaign(spec, options);
  BOOST_REQUIRE(!outcome.interrupted);

  uc::Database db(dir.path() / "out" / "results.sqlite", false);
  const std::vector<nlohmann::json> rows = db.ReadRows(uc::Columns(spec).size());
  const uc::SeriesRows series = db.ReadSeries();
  BOOST_REQUIRE(rows.size() == 12u);
  // Series exactly for the ok samples: the invalid ones (mass factor ≤ 0) have none.
  std::vector<std::int64_t> ok;
  for (const nlohmann::json& r : rows) {
    if (r[5] == "ok") ok.push_back(r[0].get<std::int64_t>());
  }
  BOOST_TEST_MESSAGE(ok.size() << " ok samples of 12");
  BOOST_REQUIRE(ok.size() >= 5u);
  BOOST_REQUIRE(ok.size() < 12u);  // some invalid
  BOOST_REQUIRE(series.size() == ok.size());

  // Each stored series equals the bucket maxima of the sample's full log (RunExperiment keeps every row): N = 1500
  // periods, M = 200 buckets, sample k in bucket ⌊200 k / 1500⌋ (k = 1500 in the last).
  const uuvsmc::app::Experiment base = uc::BuildBaseExperiment(spec.base, spec.base_dir);
  const std::vector<std::vector<double>> points = uc::SweepPoints(spec);
  std::vector<std::vector<float>> decoded;
  for (std::size_t s = 0; s < series.size(); ++s) {
    BOOST_REQUIRE(series[s].first == ok[s]);
    decoded.push_back(uc::DecodeSeries(series[s].second));
    BOOST_REQUIRE(decoded.back().size() == 1200u);
    const uuvsmc::app::Experiment ex = uc::SampleExperiment(spec, base, uc::SampleValues(spec, base, points, ok[s]));
    const uuvsmc::app::ExperimentResult full = uuvsmc::app::RunExperiment(ex);
    BOOST_REQUIRE(full.run.log.size() == 1501u);
    const std::vector<double> largest = BucketMaxima(full.run.log);
    for (std::size_t v = 0; v < 1200; ++v) {
      BOOST_TEST_CONTEXT("sample " << ok[s] << ", value " << v) {
        BOOST_TEST(decoded.back()[v] == static_cast<float>(largest[v]));
      }
    }
  }

  // envelope.csv: per bucket and DOF min, P5, P50, P95, max of the ok samples' stored values, sorted here.
  std::vector<std::string> header;
  const std::vector<std::vector<double>> csv = ReadCsv(ReadAll(dir.path() / "out" / "envelope.csv"), &header);
  BOOST_REQUIRE(header.size() == 39u);
  BOOST_TEST(header[0] == "t");
  BOOST_TEST(header[3] == "x_min");
  BOOST_TEST(header[8] == "x_nominal");
  BOOST_TEST(header[37] == "psi_max");
  BOOST_TEST(header[38] == "psi_nominal");
  BOOST_REQUIRE(csv.size() == 200u);
  // The nominal run: the base experiment's full log, bucketed here.
  const std::vector<double> nominal = [&] {
    const uuvsmc::app::ExperimentResult full = uuvsmc::app::RunExperiment(base);
    BOOST_REQUIRE(full.run.status.ok());
    return BucketMaxima(full.run.log);
  }();
  for (std::size_t j = 0; j < 200; ++j) {
    BOOST_TEST(csv[j][1] == 1.5 * static_cast<double>(j) / 200.0);  // t_from
    BOOST_TEST(csv[j][2] == 1.5 * static_cast<double>(j + 1) / 200.0);  // t_to
    for (std::size_t d = 0; d < 6; ++d) {
      std::vector<double> column;
      for (const std::vector<float>& s : decoded) column.push_back(static_cast<double>(s[d * 200 + j]));
      const double expected[5] = {*std::min_element(column.begin(), column.end()), SortedType7(column, 0.05),
                                  SortedType7(column, 0.5), SortedType7(column, 0.95),
                                  *std::max_element(column.begin(), column.end())};
      for (std::size_t q = 0; q < 5; ++q) {
        BOOST_TEST_CONTEXT("bucket " << j << ", " << header[3 + 6 * d + q]) {
          BOOST_TEST(csv[j][3 + 6 * d + q] == expected[q]);
        }
      }
      BOOST_TEST(csv[j][3 + 6 * d + 5] == static_cast<double>(static_cast<float>(nominal[d * 200 + j])));
    }
  }
  // summary.json states the grid and the count.
  const nlohmann::json summary = nlohmann::json::parse(ReadAll(dir.path() / "out" / "summary.json"));
  BOOST_TEST(summary["envelope"]["samples"] == ok.size());
  BOOST_TEST(summary["envelope"]["buckets"] == 200);
  BOOST_TEST(summary["envelope"]["t_end"].get<double>() == 1.5);
  BOOST_TEST(summary["envelope"]["file"] == "envelope.csv");
  BOOST_TEST(summary["envelope"]["nominal_status"] == "ok");
}

BOOST_AUTO_TEST_CASE(a_store_with_a_damaged_series_is_refused_naming_it, *boost::unit_test::label("slow")) {
  // Two shards merged: one of them has a series cut short (a damaged store) → InputError naming the stores.
  ScratchDir dir("campaign_envelope_damaged");
  const uc::CampaignSpec spec = uc::ParseCampaignYaml(kCampaign, "test", {});
  uc::CampaignOptions options;
  options.campaign_text = kCampaign;
  for (int shard = 0; shard < 2; ++shard) {
    options.out = dir.path() / ("s" + std::to_string(shard));
    options.shard_index = shard;
    options.shard_count = 2;
    BOOST_REQUIRE(!uc::RunCampaign(spec, options).interrupted);
  }
  {
    uc::Database db(dir.path() / "s1" / "store.sqlite", false);
    db.Exec("UPDATE series SET data = substr(data, 1, 100) WHERE idx = (SELECT min(idx) FROM series)");
  }
  try {
    static_cast<void>(uc::MergeCampaigns({dir.path() / "s0", dir.path() / "s1"}, dir.path() / "merged"));
    BOOST_FAIL("the damaged series was accepted");
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(e.field().find("s1/store.sqlite") != std::string::npos, e.field());
    BOOST_TEST(e.value().rfind("series ", 0) == 0, e.value());
    BOOST_TEST(e.allowed() == "1200 float32 values (6 DOF x 200 buckets)");
  }
  BOOST_TEST(!fs::exists(dir.path() / "merged"));
}
