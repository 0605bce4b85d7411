#include "uuvsmc/core/schedule.hpp"

#include <cmath>
#include <string>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::signals {

const char* Schedule::target_word() const noexcept { return target == Target::kWrench ? "wrench" : "thrusters"; }

const char* Schedule::form_word() const noexcept {
  switch (form) {
    case Form::kConstant:
      return "constant";
    case Form::kSteps:
      return "steps";
    case Form::kTable:
      return "table";
  }
  return "constant";
}

void Schedule::Evaluate(double t, std::size_t* index, ThrusterVector* out) const noexcept {
  const std::size_t n = times.size();
  std::size_t i = *index < n ? *index : 0;
  if (i > 0 && t < times[i]) i = 0;  // time went back: search again from the start
  while (i + 1 < n && times[i + 1] <= t) ++i;
  *index = i;
  if (form != Form::kTable || i + 1 >= n || t <= times[i]) {
    *out = values[i];  // zero-order hold; a table before its first row or after its last holds that row
    return;
  }
  // Linear interpolation on [t_i, t_{i+1}).
  const double w = (t - times[i]) / (times[i + 1] - times[i]);
  *out = values[i] + w * (values[i + 1] - values[i]);
}

void Schedule::Validate() const {
  const bool table = form == Form::kTable;
  if (values.empty() || times.size() != values.size()) {
    throw InputError(field, table ? "(no rows)" : "(no values)", table ? "a header then at least one row" : "values");
  }
  if (form == Form::kConstant && values.size() != 1) throw InputError(field, "several values", "one constant value");
  const auto n = static_cast<int>(values.front().size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string at = form == Form::kSteps ? field + "[" + std::to_string(i) + "]" : field;
    const std::string value_field = form == Form::kSteps ? at + ".value" : at;
    const auto size = static_cast<int>(values[i].size());
    if (target == Target::kWrench && size != 6) {
      throw InputError(value_field, std::to_string(size) + " values", "6 values: a body wrench [X, Y, Z, K, M, N]");
    }
    if (size < 1 || size > kMaxThrusters) {
      throw InputError(value_field, std::to_string(size) + " values",
                       "1 to " + std::to_string(kMaxThrusters) + " values, one per thruster");
    }
    if (size != n) {
      throw InputError(value_field, std::to_string(size) + " values",
                       std::to_string(n) + " values, as many as the first");
    }
    if (!values[i].allFinite()) throw InputError(value_field, "a non-finite value", "finite values");
    const double ti = times[i];
    const std::string time_field = form == Form::kSteps ? at + ".t" : at;
    if (!std::isfinite(ti)) throw InputError(time_field, "a non-finite time", "finite times");
    if (i == 0 && !table && ti != 0.0) throw InputError(time_field, FormatValue(ti), "the first step at t = 0");
    if (i > 0 && !(ti > times[i - 1])) {
      throw InputError(form == Form::kSteps ? time_field : at + " row " + std::to_string(i + 1), FormatValue(ti),
                       "times strictly increasing (the previous is " + FormatValue(times[i - 1]) + ")");
    }
  }
}

namespace {

std::string List(const ThrusterVector& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i == 0 ? "" : ", ") + FormatValue(v[i]);
  return out + "]";
}

std::string Quote(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string Schedule::ToYaml() const {
  std::string body;
  switch (form) {
    case Form::kConstant:
      body = "{constant: " + List(values.front()) + "}";
      break;
    case Form::kSteps:
      body = "{steps: [";
      for (std::size_t i = 0; i < values.size(); ++i) {
        body += (i == 0 ? "" : ", ") + std::string("{t: ") + FormatValue(times[i]) + ", value: " + List(values[i]) +
                "}";
      }
      body += "]}";
      break;
    case Form::kTable:
      body = "{table: " + Quote(table_file) + "}";
      break;
  }
  std::string out = "{";
  out += target_word();
  out += ": ";
  out += body;
  out += '}';
  return out;
}

}  // namespace uuvsmc::signals
