// Shared helpers of the symbolic proof programs (GiNaC). Each program prints one line per identity, "ok: …" or
// "MISMATCH: …" with the residual, and exits 1 if any identity fails. The programs build their matrices with the
// formula templates of uuvsmc/verify/formulas.hpp instantiated for GiNaC::ex, the source that verify and tune run.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <stdexcept>
#include <string>

#include "uuvsmc/verify/formulas.hpp"

/// The constants of the formulas as exact rationals: GiNaC would turn a double constant into a float.
template <>
struct uuvsmc::verify::formulas::FormulaTraits<GiNaC::ex> {
  static GiNaC::numeric Rational(int num, int den = 1) { return GiNaC::numeric(num, den); }
};

/// The elementary functions of the formulas as GiNaC functions (a power stays a symbolic power).
template <>
struct uuvsmc::verify::formulas::ScalarFunctions<GiNaC::ex> {
  static GiNaC::ex Sqrt(const GiNaC::ex& x) { return GiNaC::sqrt(x); }
  static GiNaC::ex Abs(const GiNaC::ex& x) { return GiNaC::abs(x); }
  static GiNaC::ex Pow(const GiNaC::ex& x, const GiNaC::ex& y) { return GiNaC::pow(x, y); }
  static GiNaC::ex Log1p(const GiNaC::ex& x) { return GiNaC::log(1 + x); }
};

namespace uuvsmc_proofs {

using GiNaC::ex;

/// Counts the identities checked and the mismatches found.
class Ledger {
 public:
  /// Checks that e simplifies to 0 (normal form of the expanded expression).
  bool ExpectZero(const std::string& what, const ex& e) {
    const ex r = GiNaC::normal(GiNaC::expand(e));
    return Record(what, r.is_zero(), r);
  }
  /// Checks that e does not simplify to 0 (used to show that a printed formula differs from the derived one).
  bool ExpectNonZero(const std::string& what, const ex& e) {
    const ex r = GiNaC::normal(GiNaC::expand(e));
    return Record(what, !r.is_zero(), r);
  }
  /// Checks a numerical agreement |a − b| ≤ tol·max(1, |b|) (library code against the symbolic result).
  bool ExpectClose(const std::string& what, double a, double b, double tol) {
    const double err = std::abs(a - b);
    const bool ok = err <= tol * std::max(1.0, std::abs(b));
    ++checked_;
    if (!ok) ++failed_;
    std::cout << (ok ? "ok: " : "MISMATCH: ") << what << " (code " << a << ", symbolic " << b << ")\n";
    return ok;
  }
  [[nodiscard]] int ExitCode() const {
    std::cout << checked_ << " identities checked, " << failed_ << " mismatches\n";
    return failed_ == 0 && checked_ > 0 ? 0 : 1;
  }

 private:
  bool Record(const std::string& what, bool ok, const ex& residual) {
    ++checked_;
    if (!ok) ++failed_;
    std::cout << (ok ? "ok: " : "MISMATCH: ") << what;
    if (!ok) std::cout << "  residual = " << residual;
    std::cout << "\n";
    return ok;
  }
  int checked_{0};
  int failed_{0};
};

/// Replaces every power base^(α·p + β) (α, β integers) by P^α · base^β, where P stands for base^p. This turns
/// expressions in base^(p+k) with a symbolic p into Laurent polynomials in two independent symbols, so that an
/// identity can be checked by polynomial arithmetic. An identity that holds for independent P and base holds in
/// particular for P = base^p. Any other exponent of base is an error.
class SplitExponent : public GiNaC::map_function {
 public:
  // Held as ex: copying a possymbol into a GiNaC::symbol makes a different symbol.
  SplitExponent(ex base, ex p, ex big_p) : base_(std::move(base)), p_(std::move(p)), big_p_(std::move(big_p)) {}
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::power>(e) && e.op(0).is_equal(base_)) {
      const ex expo = GiNaC::expand(e.op(1));
      const ex alpha = expo.coeff(p_, 1);
      const ex beta = GiNaC::expand(expo - alpha * p_);
      if (!GiNaC::is_a<GiNaC::numeric>(alpha) || !GiNaC::is_a<GiNaC::numeric>(beta) ||
          !alpha.info(GiNaC::info_flags::integer) || !beta.info(GiNaC::info_flags::integer)) {
        throw std::runtime_error("SplitExponent: unexpected exponent");
      }
      return GiNaC::pow(big_p_, alpha) * GiNaC::pow(base_, beta);
    }
    return e.map(*this);
  }

 private:
  ex base_;
  ex p_;
  ex big_p_;
};

/// A formula's matrix (verify/formulas.hpp, instantiated for GiNaC::ex) as a GiNaC matrix.
template <std::size_t N>
GiNaC::matrix ToGinac(const uuvsmc::verify::formulas::SquareArray<ex, N>& a) {
  GiNaC::matrix m(static_cast<unsigned>(N), static_cast<unsigned>(N));
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < N; ++j) m(static_cast<unsigned>(i), static_cast<unsigned>(j)) = a[i][j];
  }
  return m;
}

/// A formula's row vector as a 1×N GiNaC matrix.
template <std::size_t N>
GiNaC::matrix ToGinacRow(const std::array<ex, N>& a) {
  GiNaC::matrix m(1, static_cast<unsigned>(N));
  for (std::size_t j = 0; j < N; ++j) m(0, static_cast<unsigned>(j)) = a[j];
  return m;
}

/// ξᵀ M ξ for a 3-vector given as three expressions.
inline ex QuadraticForm(const GiNaC::matrix& m, const ex& x1, const ex& x2, const ex& x3) {
  const ex x[3] = {x1, x2, x3};
  ex sum = 0;
  for (unsigned i = 0; i < 3; ++i) {
    for (unsigned j = 0; j < 3; ++j) sum += x[i] * m(i, j) * x[j];
  }
  return sum;
}

/// Numeric value of a GiNaC expression with every symbol substituted (throws if it is not a real number).
inline double AsDouble(const ex& e) {
  const ex v = GiNaC::evalf(e);
  if (!GiNaC::is_a<GiNaC::numeric>(v)) throw std::runtime_error("AsDouble: not numeric");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace uuvsmc_proofs
