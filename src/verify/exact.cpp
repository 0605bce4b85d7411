// Exact rational verdicts (include/uuvsmc/verify/exact.hpp).
#include "uuvsmc/verify/exact.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>

#include <Eigen/Eigenvalues>

namespace uuvsmc::verify::exact {

namespace {
using Integer = boost::multiprecision::mpz_int;
}  // namespace

Rational FromDouble(double x) {
  if (!std::isfinite(x) || x == 0.0) return Rational(0);
  int exponent = 0;
  const double fraction = std::frexp(std::abs(x), &exponent);  // |x| = fraction · 2^exponent, fraction ∈ [½, 1)
  // fraction · 2^53 is an integer below 2^53 (53 significand bits; subnormals have fewer).
  const auto significand = static_cast<std::int64_t>(std::ldexp(fraction, 53));
  Integer numerator(significand);
  Integer denominator(1);
  const int shift = exponent - 53;
  if (shift >= 0) {
    numerator <<= shift;
  } else {
    denominator <<= -shift;
  }
  Rational q(numerator, denominator);  // normalised to lowest terms by the constructor
  return x < 0 ? Rational(-q) : q;
}

double ToDouble(const Rational& q) { return q.convert_to<double>(); }

std::string ToString(const Rational& q) {
  const Integer num = boost::multiprecision::numerator(q);
  const Integer den = boost::multiprecision::denominator(q);
  if (den == 1) return num.str();
  return num.str() + "/" + den.str();
}

std::optional<Rational> Parse(std::string_view text) {
  const auto digits = [](std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
  };
  bool negative = false;
  if (!text.empty() && text.front() == '-') {
    negative = true;
    text.remove_prefix(1);
  }
  const std::size_t slash = text.find('/');
  const std::string_view num_text = text.substr(0, slash);
  const std::string_view den_text = slash == std::string_view::npos ? std::string_view("1") : text.substr(slash + 1);
  if (!digits(num_text) || !digits(den_text)) return std::nullopt;
  const Integer num{std::string(num_text)};
  const Integer den{std::string(den_text)};
  if (den == 0) return std::nullopt;
  Rational q(num, den);
  return negative ? Rational(-q) : q;
}

PdDecision DecidePositiveDefinite(const std::vector<Rational>& a, std::size_t n) {
  // Row-oriented LDLᵀ without pivoting on the lower triangle: l_ij = (a_ij − Σ_{k<j} l_ik d_k l_jk)/d_j,
  // d_j = a_jj − Σ_{k<j} l_jk² d_k. Stops at the first pivot ≤ 0 (then A is not positive definite).
  PdDecision out;
  std::vector<Rational> l(n * n, Rational(0));
  out.pivots.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    Rational d = a[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= l[j * n + k] * l[j * n + k] * out.pivots[k];
    out.pivots.push_back(d);
    if (d <= 0) {
      out.first_non_positive = static_cast<int>(j);
      return out;
    }
    for (std::size_t i = j + 1; i < n; ++i) {
      Rational v = a[i * n + j];
      for (std::size_t k = 0; k < j; ++k) v -= l[i * n + k] * out.pivots[k] * l[j * n + k];
      l[i * n + j] = v / d;
    }
  }
  out.positive_definite = true;
  return out;
}

double ScaledMinEigenvalue(const std::vector<double>& a, std::size_t n) {
  const auto size = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd m(size, size);
  for (Eigen::Index i = 0; i < size; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      m(i, j) = a[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j)];
      m(j, i) = m(i, j);
    }
  }
  const Eigen::VectorXd diag = m.diagonal();
  if ((diag.array() <= 0.0).any()) {
    const double largest = diag.cwiseAbs().maxCoeff();
    if (largest > 0.0) return diag.minCoeff() / largest;
    return m.isZero() ? 0.0 : -1.0;
  }
  const Eigen::VectorXd scale = diag.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = scale.asDiagonal() * m * scale.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled, Eigen::EigenvaluesOnly).eigenvalues()(0);
}

}  // namespace uuvsmc::verify::exact
