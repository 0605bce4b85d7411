// The assumptions of certify mode as input (include/uuvsmc/io/assumptions_yaml.hpp, docs/certify.md "Assumptions").
#include "uuvsmc/io/assumptions_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "assumptions_node.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "yaml_input.hpp"

namespace uuvsmc::io {
namespace {

/// The lower limit of a value: x ≥ 0, x > 0, or 0 < x < 1.
enum class Range { kNonNegative, kPositive, kOpenUnit };

const char* RangeText(Range r) {
  switch (r) {
    case Range::kNonNegative: return "a finite number >= 0";
    case Range::kPositive: return "a finite number > 0";
    case Range::kOpenUnit: return "a number in (0, 1)";
  }
  return "";
}

double ReadInRange(const YAML::Node& node, const std::string& field, Range r, const std::string& shape) {
  const double v = detail::ReadDouble(node, field);
  const bool ok = r == Range::kNonNegative ? v >= 0.0 : r == Range::kPositive ? v > 0.0 : (v > 0.0 && v < 1.0);
  if (!ok) throw InputError(field, node.Scalar(), std::string(RangeText(r)) + shape);
  return v;
}

/// N numbers, or one scalar for all N. `unit` is what a value means, for the message.
template <std::size_t N>
std::array<double, N> ReadList(const YAML::Node& node, const std::string& field, Range r, bool scalar_for_all) {
  const std::string shape = scalar_for_all ? " (one for all, or a list of " + std::to_string(N) + ")"
                                           : " (a list of " + std::to_string(N) + ")";
  std::array<double, N> out{};
  if (node.IsScalar() && scalar_for_all) {
    out.fill(ReadInRange(node, field, r, shape));
    return out;
  }
  if (!node.IsSequence()) {
    throw InputError(field, detail::DescribeShape(node),
                     std::string(scalar_for_all ? "one number or " : "") + "a list of " + std::to_string(N) + " " +
                         RangeText(r) + " values");
  }
  if (node.size() != N) {
    throw InputError(field, "a list of " + std::to_string(node.size()),
                     "a list of exactly " + std::to_string(N) + " values" +
                         (scalar_for_all ? std::string(", or one number for all") : std::string()));
  }
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = ReadInRange(node[i], field + "[" + std::to_string(i) + "]", r, shape);
  }
  return out;
}

Vector6 ToVector6(const std::array<double, 6>& a) {
  Vector6 v;
  for (int i = 0; i < 6; ++i) v[i] = a[static_cast<std::size_t>(i)];
  return v;
}

template <std::size_t N>
std::string ListText(const std::array<double, N>& a) {
  bool all_equal = true;
  for (const double x : a) all_equal = all_equal && x == a[0];
  if (all_equal) return FormatValue(a[0]) + " (all " + std::to_string(N) + ")";
  std::string out = "[";
  for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + FormatValue(a[i]);
  return out + "]";
}

std::array<double, 6> ToArray(const Vector6& v) {
  std::array<double, 6> a{};
  for (int i = 0; i < 6; ++i) a[static_cast<std::size_t>(i)] = v[i];
  return a;
}

}  // namespace

namespace detail {

AssumptionsInput ReadAssumptionsNode(const YAML::Node& node, const std::string& path, const std::string& source) {
  const std::string allowed = "a mapping of the keys xdot2_bound, e2_initial, angular_rate_bound, lipschitz, lambda, "
                              "sgn_integral_bound, gamma_dot_bound, s0_bound, z0_bound, kappa_fraction";
  if (!node.IsMap()) throw InputError(path.empty() ? source : path, DescribeShape(node), allowed);
  RejectDuplicateKeys(node, path, DescribeShape);
  RejectUnknownKeys(node, path, std::set<std::string>(kAssumptionKeys.begin(), kAssumptionKeys.end()));
  const auto name = [&](const char* key) { return path.empty() ? std::string(key) : path + "." + key; };
  AssumptionsInput in;
  if (node["xdot2_bound"]) in.xdot2_bound = ReadList<12>(node["xdot2_bound"], name("xdot2_bound"), Range::kNonNegative, true);
  if (node["e2_initial"]) in.e2_initial = ReadList<12>(node["e2_initial"], name("e2_initial"), Range::kNonNegative, true);
  if (node["angular_rate_bound"]) {
    in.angular_rate_bound = ReadInRange(node["angular_rate_bound"], name("angular_rate_bound"), Range::kNonNegative, "");
  }
  if (node["lipschitz"]) in.lipschitz = ReadInRange(node["lipschitz"], name("lipschitz"), Range::kPositive, "");
  if (node["lambda"]) {
    // Λ = blockdiag(λ₁I, λ₂I) is positive definite exactly when λ₁ > 0 and λ₂ > 0.
    const YAML::Node& l = node["lambda"];
    if (!l.IsSequence() || l.size() != 2) {
      throw InputError(name("lambda"), DescribeShape(l),
                       "[lambda1, lambda2], both > 0 (Lambda = blockdiag(lambda1 I, lambda2 I) positive definite)");
    }
    std::array<double, 2> v{};
    for (std::size_t i = 0; i < 2; ++i) {
      const std::string f = name("lambda") + "[" + std::to_string(i) + "]";
      v[i] = ReadDouble(l[i], f);
      if (!(v[i] > 0.0)) {
        throw InputError(f, l[i].Scalar(),
                         "a number > 0: Lambda = blockdiag(lambda1 I, lambda2 I) must be positive definite");
      }
    }
    in.lambda = v;
  }
  if (node["sgn_integral_bound"]) {
    in.sgn_integral_bound = ReadInRange(node["sgn_integral_bound"], name("sgn_integral_bound"), Range::kPositive, "");
  }
  if (node["gamma_dot_bound"]) {
    in.gamma_dot_bound = ToVector6(ReadList<6>(node["gamma_dot_bound"], name("gamma_dot_bound"), Range::kNonNegative, true));
  }
  if (node["s0_bound"]) in.s0_bound = ToVector6(ReadList<6>(node["s0_bound"], name("s0_bound"), Range::kNonNegative, true));
  if (node["z0_bound"]) in.z0_bound = ToVector6(ReadList<6>(node["z0_bound"], name("z0_bound"), Range::kNonNegative, true));
  if (node["kappa_fraction"]) {
    in.kappa_fraction = ReadInRange(node["kappa_fraction"], name("kappa_fraction"), Range::kOpenUnit, "");
  }
  return in;
}

}  // namespace detail

AssumptionsInput ParseAssumptionsYaml(const std::string& text, const std::string& field) {
  if (!IsValidUtf8(text)) throw InputError(field, "text with bytes that are not UTF-8", "YAML text in UTF-8");
  const std::string allowed = "a YAML mapping of assumption keys (docs/certify.md)";
  YAML::Node root;
  try {
    root = detail::LoadOneDocument(text, field, allowed);
  } catch (const YAML::Exception& e) {
    throw InputError(field, "YAML syntax error at line " + std::to_string(e.mark.line + 1), allowed);
  }
  return detail::ReadAssumptionsNode(root, "", field);
}

AssumptionsInput LoadAssumptionsYaml(const std::string& path, const std::string& field) {
  return ParseAssumptionsYaml(ReadInputFile(path, field, "YAML assumptions file"), field);
}

std::optional<AssumptionsInput> LoadAssumptionsSection(const std::string& path, const std::string& field) {
  const std::string text = ReadInputFile(path, field, "YAML file");
  YAML::Node root;
  try {
    root = detail::LoadOneDocument(text, field, "a YAML mapping");
  } catch (const YAML::Exception& e) {
    throw InputError(field, "YAML syntax error at line " + std::to_string(e.mark.line + 1), "a YAML mapping");
  }
  if (!root.IsMap() || !root["assumptions"]) return std::nullopt;
  return detail::ReadAssumptionsNode(root["assumptions"], "assumptions", field);
}

std::string AssumptionValueText(const verify::CertifyAssumptions& a, int field) {
  switch (field) {
    case 0: return std::string("xdot2_bound = ") + ListText(a.xdot2_bound);
    case 1: return std::string("e2_initial = ") + ListText(a.e2_initial);
    case 2: return "angular_rate_bound = " + FormatValue(a.angular_rate_bound);
    case 3: return "lipschitz = " + FormatValue(a.lipschitz);
    case 4: return "lambda = [" + FormatValue(a.lambda1) + ", " + FormatValue(a.lambda2) + "]";
    case 5: return "sgn_integral_bound = " + FormatValue(a.sgn_integral_bound);
    case 6:
      return a.gamma_dot_bound ? "gamma_dot_bound = " + ListText(ToArray(*a.gamma_dot_bound))
                               : std::string("gamma_dot_bound = (derived by the theorem)");
    case 7: return "s0_bound = " + ListText(ToArray(a.s0_bound));
    case 8: return "z0_bound = " + ListText(ToArray(a.z0_bound));
    case 9: return "kappa_fraction = " + FormatValue(a.kappa_fraction);
    default: return "";
  }
}

void ApplyAssumptions(const AssumptionsInput& in, const std::string& source, verify::CertifyAssumptions* a,
                      std::array<std::string, 10>* provenance) {
  std::vector<int> set;
  if (in.xdot2_bound) a->xdot2_bound = *in.xdot2_bound, set.push_back(0);
  if (in.e2_initial) a->e2_initial = *in.e2_initial, set.push_back(1);
  if (in.angular_rate_bound) a->angular_rate_bound = *in.angular_rate_bound, set.push_back(2);
  if (in.lipschitz) a->lipschitz = *in.lipschitz, set.push_back(3);
  if (in.lambda) a->lambda1 = (*in.lambda)[0], a->lambda2 = (*in.lambda)[1], set.push_back(4);
  if (in.sgn_integral_bound) a->sgn_integral_bound = *in.sgn_integral_bound, set.push_back(5);
  if (in.gamma_dot_bound) a->gamma_dot_bound = *in.gamma_dot_bound, set.push_back(6);
  if (in.s0_bound) a->s0_bound = *in.s0_bound, set.push_back(7);
  if (in.z0_bound) a->z0_bound = *in.z0_bound, set.push_back(8);
  if (in.kappa_fraction) a->kappa_fraction = *in.kappa_fraction, set.push_back(9);
  for (const int i : set) (*provenance)[static_cast<std::size_t>(i)] = AssumptionValueText(*a, i) + ": " + source;
}

}  // namespace uuvsmc::io
