// The data documents of the tune and benchmark reports (docs/report.md "What the page shows"), built in
// tune_bench.cpp; report.cpp dispatches to them.
#pragma once

#include <nlohmann/json.hpp>

#include "uuvsmc/report/report.hpp"

namespace uuvsmc::report {

/// The tune report of a `tune --history` document (files.root: the history JSON, or a gains file with
/// FILE.history.json beside it). @throws InputError naming the file and the member that is missing or mistyped.
[[nodiscard]] nlohmann::json TuneDoc(const FileSource& files);

/// The benchmark report of a results folder (report.json of benchmarks/report.py) or of a file: that report.json,
/// or a raw Google Benchmark --benchmark_out JSON. @throws InputError naming the file and the member.
[[nodiscard]] nlohmann::json BenchmarkDoc(const FileSource& files);

/// What a JSON file (already parsed) is among the tune and benchmark documents: kTune, kBenchmark, or nullopt.
[[nodiscard]] std::optional<SourceKind> DetectTuneOrBenchmark(const nlohmann::json& j);

}  // namespace uuvsmc::report
