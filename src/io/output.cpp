#include "uuvsmc/io/output.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <nlohmann/json.hpp>

#include "uuvsmc/build_info.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/sim/log_sinks.hpp"

namespace uuvsmc::io {
namespace {

using nlohmann::json;

json ToJson(const Vector6& v) { return json(std::vector<double>(v.data(), v.data() + 6)); }
json ToJson(const Vector8& v) { return json(std::vector<double>(v.data(), v.data() + 8)); }
json ToJson(const metrics::Array6& a) {
  json out = json::array();
  for (const auto& x : a) out.push_back(x ? json(*x) : json(nullptr));
  return out;
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path, const std::string& content) {
  // POSIX calls rather than a stream: each failure has its errno, which the error reports as the reason.
  const std::string tmp = path.string() + ".tmp." + std::to_string(::getpid());
  const auto fail = [&](int error_number, bool remove_tmp) {
    if (remove_tmp) ::unlink(tmp.c_str());
    throw IoError::FromErrno(path.string(), "write", error_number);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(errno, false);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      fail(e, true);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail(errno, true);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail(errno, true);
}

std::string TrajectoryCsv(const std::vector<sim::LogRow>& log, int every) {
  std::string out;
  out.reserve(log.size() / static_cast<std::size_t>(std::max(every, 1)) * 1200 + 4096);
  sim::AppendCsvHeader(&out);  // the formatter is the sim's, shared with sim::StreamingCsvLog
  const std::size_t step = static_cast<std::size_t>(std::max(every, 1));
  for (std::size_t k = 0; k < log.size(); ++k) {
    if (k % step != 0 && k + 1 != log.size()) continue;
    sim::AppendCsvRow(log[k], &out);
  }
  return out;
}

std::string MetricsJson(const RunDescription& run, const metrics::RunMetrics& m,
                        const metrics::MetricsOptions& options, const sim::RunResult& result) {
  json j;
  j["scenario"] = run.scenario;
  j["controller"] = run.controller;
  j["observer"] = run.observer;
  j["integrator"] = run.integrator;
  j["dt"] = run.dt;
  j["t_end"] = run.t_end;
  j["status"] = {{"code", sim::ToString(result.status.code)},
                 {"t", result.status.t},
                 {"message", result.status.message}};
  j["tracking"] = {{"rmse", ToJson(m.tracking.rmse)},
                   {"convergence_time", ToJson(m.tracking.convergence_time)},
                   {"convergence_time_alt", ToJson(m.tracking.convergence_time_alt)},
                   {"steady_state_error", ToJson(m.tracking.steady_state_error)},
                   {"final_error", ToJson(m.tracking.final_error)},
                   {"units", "m for x, y, z; deg for phi, theta, psi"},
                   {"settling_band", options.settling_band},
                   {"settling_band_alt", options.settling_band_alt},
                   {"steady_state_fraction", options.steady_state_fraction}};
  if (m.observer) {
    j["observer_error"] = {{"current_rmse", ToJson(m.observer->current_rmse)},
                           {"disturbance_rmse", ToJson(m.observer->disturbance_rmse)},
                           {"disturbance_rmse_force", ToJson(m.observer->disturbance_rmse_force)},
                           {"units", "current m/s, rad/s; disturbance m/s^2, rad/s^2 (force: N, N m)"}};
  }
  j["thrust"] = {{"saturation_fraction", m.thrust.saturation_fraction},
                 {"total_variation_per_s", ToJson(m.thrust.total_variation_per_s)},
                 {"energy", m.thrust.energy}};
  j["integrator_stats"] = {{"steps", result.stats.steps},
                           {"rhs_evals", result.stats.rhs_evals},
                           {"error_test_failures", result.stats.error_test_failures},
                           {"nonlinear_convergence_failures", result.stats.nonlinear_convergence_failures},
                           {"reinitialisations", result.stats.reinitialisations}};
  j["wall_time_s"] = result.wall_time_s;
  j["settings"] = {{"rtol", run.rtol},
                   {"atol", run.atol},
                   {"observer_substeps", run.observer_substeps},
                   {"seed", run.seed},
                   {"gains_yaml", run.gains_yaml},
                   {"readings", run.readings}};
  j["build"] = {{"version", build_info::kVersion},
                {"git", build_info::kGitDescribe},
                {"build_type", build_info::kBuildType},
                {"compiler", build_info::kCompiler}};
  return j.dump(2) + "\n";
}

}  // namespace uuvsmc::io
