// uuvsmc-check-certificate FILE.json: the standalone checker of the certificates `uuvsmc verify --certificate` writes
// (docs/certify.md "Certificates and the checker"). It links only nlohmann-json and GMP (gmpxx): it shares no code
// with the library's verify/, and recomputes every certificate from its numbers with its own transcription of the
// formulas:
//  - "decomposition-lmi" (Theorem 2, per DOF): Π, Π₁, Π₂ of docs/equations.md §7.4 and the family
//    Π₁(a,b,c) = Π₁ + a S₁₂ + b S₂₂ + c S₂₃, Π₂(a,b,c) = Π₂ − 2a S₁₁ − (b/2) S₁₂ − c S₁₃ (proofs/vdot_family.md),
//    and Π₁(a,b,c) − t₁Π, Π₂(a,b,c) − t₂Π, Π − ℓI, from the gains of the file; each must equal the stored matrix
//    exactly;
//  - "hurwitz-2" (Theorem 1): μ₁ = β₂/β₁ > 0 and μ₂ = β₃/β₁ > 0 exactly;
//  - "sliding-l1" (Theorem 1, per observer channel): μ₁ = β₂/β₁, μ₂ = β₃/β₁ exactly, and ‖g‖₁ of the impulse
//    response g of s/(s² + μ₁s + μ₂) by its own method — Taylor steps of the state (g, ġ) in 192-bit GMP floats,
//    |g| integrated exactly per step, with an explicit bound on the truncation, the propagated error and the tail
//    (the tail and the propagation by the quadratic Lyapunov function AᵀP + PA = −I solved in rationals) — against
//    the certificate's enclosure and the sliding condition sup_t(e₂(0)|g(t)| + δ∫₀ᵗ|g|) < β₁ with the checker's own
//    upper bound of the left side ("sliding-l1-split", the same check: the split bound is one bound of that sup).
// Every matrix with the claim positive_definite is decided by leading principal minors computed by Bareiss'
// fraction-free elimination in integers (the library uses an LDLᵀ in rationals: a different algorithm);
// positive_semidefinite by every principal minor.
// Exit codes: 0 "valid: …", 1 "invalid: <which claim failed>", 2 "unreadable: <why>".
#include <gmpxx.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

/// The file is not a certificate (exit 2).
struct Unreadable : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A claim of the certificate does not hold (exit 1).
struct Invalid : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Matrix = std::vector<std::vector<mpq_class>>;

/// "p", "-p" or "p/q" with q > 0, decimal digits only, in lowest terms.
mpq_class ParseRational(const json& j, const std::string& what) {
  if (!j.is_string()) throw Unreadable(what + " is not a rational string");
  const std::string s = j.get<std::string>();
  std::size_t i = (!s.empty() && s[0] == '-') ? 1 : 0;
  const std::size_t slash = s.find('/');
  const auto digits = [&](std::size_t from, std::size_t to) {
    if (from >= to) return false;
    for (std::size_t k = from; k < to; ++k) {
      if (s[k] < '0' || s[k] > '9') return false;
    }
    return true;
  };
  const std::size_t end_num = slash == std::string::npos ? s.size() : slash;
  if (!digits(i, end_num) || (slash != std::string::npos && !digits(slash + 1, s.size()))) {
    throw Unreadable(what + " = \"" + s + "\" is not a rational p/q");
  }
  const mpz_class num(s.substr(0, end_num), 10);
  const mpz_class den = slash == std::string::npos ? mpz_class(1) : mpz_class(s.substr(slash + 1), 10);
  if (den == 0) throw Unreadable(what + " has a zero denominator");
  mpz_class common;
  mpz_gcd(common.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  if (common != 1 && num != 0) throw Unreadable(what + " = \"" + s + "\" is not in lowest terms");
  mpq_class q(num, den);
  q.canonicalize();
  return q;
}

const json& At(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw Unreadable(where + " has no \"" + key + "\"");
  return j.at(key);
}

std::vector<mpq_class> RationalList(const json& j, std::size_t n, const std::string& what) {
  if (!j.is_array() || j.size() != n) throw Unreadable(what + " is not a list of " + std::to_string(n));
  std::vector<mpq_class> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(ParseRational(j[i], what + "[" + std::to_string(i) + "]"));
  return out;
}

std::string Str(const mpq_class& q) { return q.get_str(); }

/// A double in 17 significant digits.
std::string Full(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", x);
  return buffer;
}

// ----------------------------------------------------------------------------------------- positive definiteness

/// The matrix times the lcm of its denominators, as integers (a positive scaling: signs of minors are kept).
std::vector<std::vector<mpz_class>> ToIntegers(const Matrix& a) {
  mpz_class l = 1;
  for (const auto& row : a) {
    for (const mpq_class& x : row) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
  }
  std::vector<std::vector<mpz_class>> m(a.size(), std::vector<mpz_class>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < a.size(); ++j) m[i][j] = a[i][j].get_num() * (l / a[i][j].get_den());
  }
  return m;
}

/// The leading principal minors of the integer matrix m by Bareiss' fraction-free elimination without pivoting:
/// after step k the entry m[k][k] is the (k+1)-th leading minor. Stops at the first minor that is 0 (later ones are
/// not produced; the caller needs only their signs up to there).
std::vector<mpz_class> LeadingMinorsBareiss(std::vector<std::vector<mpz_class>> m) {
  const std::size_t n = m.size();
  std::vector<mpz_class> minors;
  mpz_class previous = 1;
  for (std::size_t k = 0; k < n; ++k) {
    minors.push_back(m[k][k]);
    if (m[k][k] == 0) break;
    for (std::size_t i = k + 1; i < n; ++i) {
      for (std::size_t j = k + 1; j < n; ++j) {
        m[i][j] = (m[i][j] * m[k][k] - m[i][k] * m[k][j]);
        mpz_divexact(m[i][j].get_mpz_t(), m[i][j].get_mpz_t(), previous.get_mpz_t());
      }
    }
    previous = m[k][k];
  }
  return minors;
}

/// det by Bareiss with row pivoting (for the principal minors of the semidefinite test).
mpz_class DeterminantBareiss(std::vector<std::vector<mpz_class>> m) {
  const std::size_t n = m.size();
  if (n == 0) return 1;
  int sign = 1;
  mpz_class previous = 1;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (m[k][k] == 0) {
      std::size_t p = k + 1;
      while (p < n && m[p][k] == 0) ++p;
      if (p == n) return 0;
      std::swap(m[p], m[k]);
      sign = -sign;
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      for (std::size_t j = k + 1; j < n; ++j) {
        m[i][j] = (m[i][j] * m[k][k] - m[i][k] * m[k][j]);
        mpz_divexact(m[i][j].get_mpz_t(), m[i][j].get_mpz_t(), previous.get_mpz_t());
      }
    }
    previous = m[k][k];
  }
  return sign * m[n - 1][n - 1];
}

bool Symmetric(const Matrix& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (a[i][j] != a[j][i]) return false;
    }
  }
  return true;
}

/// "" when a ≻ 0, else why not.
std::string WhyNotPositiveDefinite(const Matrix& a) {
  if (!Symmetric(a)) return "is not symmetric";
  const std::vector<mpz_class> minors = LeadingMinorsBareiss(ToIntegers(a));
  for (std::size_t k = 0; k < minors.size(); ++k) {
    if (minors[k] <= 0) return "is not positive definite (leading minor " + std::to_string(k + 1) + " <= 0)";
  }
  return "";
}

/// "" when a ⪰ 0 (every principal minor ≥ 0), else why not.
std::string WhyNotPositiveSemidefinite(const Matrix& a) {
  if (!Symmetric(a)) return "is not symmetric";
  const std::size_t n = a.size();
  if (n > 16) return "is too large for the principal-minor test";
  const std::vector<std::vector<mpz_class>> m = ToIntegers(a);
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < n; ++i) {
      if (mask & (1u << i)) idx.push_back(i);
    }
    std::vector<std::vector<mpz_class>> sub(idx.size(), std::vector<mpz_class>(idx.size()));
    for (std::size_t i = 0; i < idx.size(); ++i) {
      for (std::size_t j = 0; j < idx.size(); ++j) sub[i][j] = m[idx[i]][idx[j]];
    }
    if (DeterminantBareiss(sub) < 0) return "is not positive semidefinite (a principal minor < 0)";
  }
  return "";
}

// ------------------------------------------------------------------------------------------------ the certificate

struct Number {
  std::optional<mpq_class> exact;
  mpq_class lo;
  mpq_class hi;
};

struct Cert {
  std::string where;  // "theorem2.decomposition (dof 0)" for messages
  std::string kind;
  std::optional<int> dof;
  std::optional<int> channel;
  std::map<std::string, Number> numbers;
  std::map<std::string, std::pair<Matrix, std::string>> matrices;  // name -> (entries, claim)
};

mpq_class FromJsonDouble(const json& j, const std::string& what) {
  if (!j.is_number()) throw Unreadable(what + " is not a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) throw Unreadable(what + " is not finite");
  return mpq_class(x);  // exact: every double is a dyadic rational
}

Cert ReadCert(const json& j, const std::string& theorem) {
  Cert c;
  const std::string condition = At(j, "condition", theorem).is_string() ? j.at("condition").get<std::string>() : "";
  const json& dof = At(j, "dof", condition);
  const json& channel = At(j, "channel", condition);
  if (dof.is_number_integer()) c.dof = dof.get<int>();
  if (channel.is_number_integer()) c.channel = channel.get<int>();
  c.where = condition + (c.dof ? " (dof " + std::to_string(*c.dof) + ")" : "") +
            (c.channel ? " (channel " + std::to_string(*c.channel) + ")" : "");
  if (!At(j, "kind", c.where).is_string()) throw Unreadable(c.where + ": kind is not a string");
  c.kind = j.at("kind").get<std::string>();
  for (const json& n : At(j, "numbers", c.where)) {
    const std::string name = At(n, "name", c.where).get<std::string>();
    Number num;
    const json& exact = At(n, "exact", c.where + " " + name);
    if (exact.is_string() && !exact.get<std::string>().empty()) num.exact = ParseRational(exact, c.where + " " + name);
    num.lo = FromJsonDouble(At(n, "lo", c.where + " " + name), c.where + " " + name + ".lo");
    num.hi = FromJsonDouble(At(n, "hi", c.where + " " + name), c.where + " " + name + ".hi");
    if (!c.numbers.emplace(name, num).second) throw Unreadable(c.where + ": number " + name + " given twice");
  }
  for (const json& m : At(j, "matrices", c.where)) {
    const std::string name = At(m, "name", c.where).get<std::string>();
    const int rows = At(m, "rows", c.where + " " + name).get<int>();
    const int cols = At(m, "cols", c.where + " " + name).get<int>();
    if (rows <= 0 || rows != cols || rows > 64) throw Unreadable(c.where + ": matrix " + name + " is not square");
    const std::vector<mpq_class> flat = RationalList(At(m, "entries", c.where + " " + name),
                                                     static_cast<std::size_t>(rows * cols), c.where + " " + name);
    Matrix a(static_cast<std::size_t>(rows), std::vector<mpq_class>(static_cast<std::size_t>(cols)));
    for (int r = 0; r < rows; ++r) {
      for (int k = 0; k < cols; ++k) a[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)] = flat[static_cast<std::size_t>(r * cols + k)];
    }
    if (!c.matrices.emplace(name, std::make_pair(a, At(m, "claim", c.where + " " + name).get<std::string>())).second) {
      throw Unreadable(c.where + ": matrix " + name + " given twice");
    }
  }
  return c;
}

/// Every number: lo ≤ hi; with an exact value, its doubles lo and hi are within one ulp of it (they are the double
/// nearest to it: verify/certify.hpp ExactNumber).
void CheckNumbers(const Cert& c) {
  for (const auto& [name, n] : c.numbers) {
    if (n.lo > n.hi) throw Invalid(c.where + ": number " + name + " has lo > hi");
    if (!n.exact) continue;
    const double lo = n.lo.get_d(), hi = n.hi.get_d();  // exact: they were doubles
    if (*n.exact < mpq_class(std::nextafter(lo, -HUGE_VAL)) || *n.exact > mpq_class(std::nextafter(hi, HUGE_VAL))) {
      throw Invalid(c.where + ": number " + name + " = " + Str(*n.exact) + " is not within one ulp of its [lo, hi]");
    }
  }
}

/// Every matrix's claim, decided here.
void CheckClaims(const Cert& c) {
  for (const auto& [name, entry] : c.matrices) {
    const auto& [a, claim] = entry;
    std::string why;
    if (claim == "positive_definite") {
      why = WhyNotPositiveDefinite(a);
    } else if (claim == "positive_semidefinite") {
      why = WhyNotPositiveSemidefinite(a);
    } else if (!claim.empty()) {
      throw Invalid(c.where + ": matrix " + name + " has the unknown claim \"" + claim + "\"");
    }
    if (!why.empty()) throw Invalid(c.where + ": matrix " + name + " " + why);
  }
}

const mpq_class& ExactNumber(const Cert& c, const std::string& name) {
  const auto it = c.numbers.find(name);
  if (it == c.numbers.end()) throw Invalid(c.where + ": number " + name + " is missing");
  if (!it->second.exact) throw Invalid(c.where + ": number " + name + " has no exact value");
  return *it->second.exact;
}

void RequireEqual(const Cert& c, const std::string& name, const mpq_class& expected, const std::string& source) {
  const mpq_class& got = ExactNumber(c, name);
  if (got != expected) {
    throw Invalid(c.where + ": number " + name + " = " + Str(got) + " is not " + source + " = " + Str(expected));
  }
}

/// The stored matrix `name` must be present and equal `expected` entry by entry.
void RequireMatrix(const Cert& c, const std::string& name, const Matrix& expected) {
  const auto it = c.matrices.find(name);
  if (it == c.matrices.end()) throw Invalid(c.where + ": matrix " + name + " is missing");
  const Matrix& a = it->second.first;
  if (a.size() != expected.size()) throw Invalid(c.where + ": matrix " + name + " has the wrong size");
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (a[i][j] != expected[i][j]) {
        throw Invalid(c.where + ": matrix " + name + " entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) +
                      ") = " + Str(a[i][j]) + " differs from its recomputation " + Str(expected[i][j]));
      }
    }
  }
  if (it->second.second != "positive_definite" && it->second.second != "positive_semidefinite") {
    throw Invalid(c.where + ": matrix " + name + " claims \"" + it->second.second +
                  "\", not positive_definite or positive_semidefinite");
  }
}

struct Gains {
  mpq_class m;
  std::vector<mpq_class> C, K1, K2, K3, K4;
  bool observer{false};
  mpq_class l1, l2, beta1, beta2, beta3;
};

struct Assumptions {
  std::vector<mpq_class> xdot2_bound, e2_initial;
  std::optional<std::vector<mpq_class>> gamma_dot_bound;
};

// ------------------------------------------------------------------------------------------- decomposition-lmi

Matrix Zero3() { return Matrix(3, std::vector<mpq_class>(3, mpq_class(0))); }

/// Theorem 2 per DOF: Π, Π₁, Π₂ of docs/equations.md §7.4 transcribed here, the (a, b, c) family, the t-shifts.
void CheckDecomposition(const Cert& c, const Gains& g) {
  if (!c.dof || *c.dof < 0 || *c.dof > 5) throw Invalid(c.where + ": a decomposition-lmi certificate needs a dof 0..5");
  const std::size_t i = static_cast<std::size_t>(*c.dof);
  std::string at = "[";  // (appended: GCC 12's -Wrestrict misfires on "[" + std::to_string(i))
  at += std::to_string(i);
  at += "]";
  RequireEqual(c, "m", g.m, "the gains' m");
  RequireEqual(c, "C", g.C[i], "the gains' C" + at);
  RequireEqual(c, "k1", g.K1[i], "the gains' K1" + at);
  RequireEqual(c, "k2", g.K2[i], "the gains' K2" + at);
  RequireEqual(c, "k3", g.K3[i], "the gains' K3" + at);
  RequireEqual(c, "k4", g.K4[i], "the gains' K4" + at);
  const mpq_class& m = g.m;
  const mpq_class& k1 = g.K1[i];
  const mpq_class& k2 = g.K2[i];
  const mpq_class& k3 = g.K3[i];
  const mpq_class& k4 = g.K4[i];
  if (m <= 2) throw Invalid(c.where + ": m = " + Str(m) + " is not > 2");
  const mpq_class a = ExactNumber(c, "a");
  const mpq_class b = ExactNumber(c, "b");
  const mpq_class cc = ExactNumber(c, "c");
  const mpq_class t1 = ExactNumber(c, "t1");
  const mpq_class t2 = ExactNumber(c, "t2");
  if (t1 <= 0 || t2 <= 0) throw Invalid(c.where + ": t1 and t2 must be > 0");
  const mpq_class half(1, 2);
  Matrix pi = Zero3();
  pi[0][0] = half * (2 * m / (m - 1) * k3 + k1 * k1);
  pi[0][1] = pi[1][0] = half * k1 * k2;
  pi[0][2] = pi[2][0] = -half * k1;
  pi[1][1] = half * (2 * k4 + k2 * k2);
  pi[1][2] = pi[2][1] = -half * k2;
  pi[2][2] = 1;
  Matrix p1 = Zero3();
  p1[0][0] = k1 * (m * k3 + (m - 1) * k1 * k1) / m;
  p1[0][2] = p1[2][0] = -(m - 1) * k1 * k1 / m;
  p1[1][1] = k1 * ((3 * m - 1) * k2 * k2 + m * k4) / m;
  p1[1][2] = p1[2][1] = -(2 * m - 1) * k1 * k2 / m;
  p1[2][2] = (m - 1) * k1 / m;
  Matrix p2 = Zero3();
  p2[0][0] = k2 * (k3 + (3 * m - 2) / m * k1 * k1);
  p2[1][1] = k2 * (k2 * k2 + k4);
  p2[1][2] = p2[2][1] = -k2 * k2;
  p2[2][2] = k2;
  // The family: S₁₂ = e₁e₂ᵀ + e₂e₁ᵀ etc.
  Matrix p1abc = p1;
  p1abc[0][1] += a;
  p1abc[1][0] += a;
  p1abc[1][1] += b;
  p1abc[1][2] += cc;
  p1abc[2][1] += cc;
  Matrix p2abc = p2;
  p2abc[0][0] -= 2 * a;
  p2abc[0][1] -= b / 2;
  p2abc[1][0] -= b / 2;
  p2abc[0][2] -= cc;
  p2abc[2][0] -= cc;
  Matrix shifted1 = p1abc;
  Matrix shifted2 = p2abc;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t k = 0; k < 3; ++k) {
      shifted1[r][k] -= t1 * pi[r][k];
      shifted2[r][k] -= t2 * pi[r][k];
    }
  }
  RequireMatrix(c, "Pi", pi);
  RequireMatrix(c, "Pi1abc", p1abc);
  RequireMatrix(c, "Pi2abc", p2abc);
  RequireMatrix(c, "Pi1abc_minus_t1Pi", shifted1);
  RequireMatrix(c, "Pi2abc_minus_t2Pi", shifted2);
  // The lower bound ℓ on λ_min(Π) of the time bound, when the certificate gives one: Π − ℓI ≻ 0.
  if (c.numbers.count("l") != 0) {
    const mpq_class l = ExactNumber(c, "l");
    if (l <= 0) throw Invalid(c.where + ": l must be > 0");
    Matrix shifted = pi;
    for (std::size_t r = 0; r < 3; ++r) shifted[r][r] -= l;
    RequireMatrix(c, "Pi_minus_lI", shifted);
  }
  if (c.matrices.at("Pi").second != "positive_definite") throw Invalid(c.where + ": Pi must claim positive_definite");
}

// ---------------------------------------------------------------------------------------------------- sliding-l1

/// An upper and a lower bound on ‖g‖₁ and an upper bound on sup_t (e₀|g(t)| + δ∫₀ᵗ|g|), for
/// g'' + μ₁g' + μ₂g = 0, g(0) = 1, g'(0) = −μ₁ (the impulse response of s/(s² + μ₁s + μ₂)).
struct L1Result {
  double l1_lo{0.0};
  double l1_hi{0.0};
  double sup_hi{0.0};
  bool settled{false};
};

L1Result ImpulseResponseL1(const mpq_class& mu1, const mpq_class& mu2, const mpq_class& e0, const mpq_class& delta) {
  constexpr unsigned kBits = 192;
  constexpr int kTerms = 30;
  using F = mpf_class;
  const F f_mu1(mu1, kBits), f_mu2(mu2, kBits), f_e0(e0, kBits), f_delta(delta, kBits);
  // A = [0 1; −μ₂ −μ₁]; the Lyapunov matrix AᵀP + PA = −I solved exactly:
  // p12 = 1/(2μ₂), p22 = (1 + 2 p12)/(2μ₁), p11 = μ₁ p12 + μ₂ p22.
  const mpq_class p12 = 1 / (2 * mu2);
  const mpq_class p22 = (1 + 2 * p12) / (2 * mu1);
  const mpq_class p11 = mu1 * p12 + mu2 * p22;
  // Eigenvalues of P (2×2 closed form), rounded outward by using a slightly smaller/larger value.
  const F tr(p11 + p22, kBits), det(p11 * p22 - p12 * p12, kBits);
  F disc = sqrt(tr * tr / 4 - det);
  const F widen(F(1e-50, kBits));
  const F lam_min = (tr / 2 - disc) * (1 - widen);
  const F lam_max = (tr / 2 + disc) * (1 + widen);
  // ‖x(t)‖₂ ≤ K‖x(s)‖₂ for t ≥ s, and the decay rate σ of V = xᵀPx: V̇ = −‖x‖² ≤ −V/λ_max.
  const F K = sqrt(lam_max / lam_min);
  // ‖A‖₂ ≤ ‖A‖_F; a step h with h‖A‖ ≤ 1/4 (at most one zero of g per step: zeros are π/ω ≥ π/‖A‖ apart).
  const F norm_a = sqrt(1 + f_mu1 * f_mu1 + f_mu2 * f_mu2);
  const F h = 1 / (4 * norm_a);
  // Taylor remainder factor per step, for the state (g, ġ) whose second component is a series one term shorter:
  // (h‖A‖)^N/N! · e^(h‖A‖) ≤ 2 (1/4)^N/N!.
  F rho(2, kBits);
  for (int k = 1; k <= kTerms; ++k) rho = rho / (4 * k);
  F g(1, kBits), gd = -f_mu1;  // the computed state x̃ = (g, ġ)
  F integral(0, kBits), err(0, kBits), state_err(0, kBits), sup(0, kBits);
  const F rounding(1e-50, kBits);  // 192-bit arithmetic: ~1e-57 relative per operation
  L1Result out;
  constexpr long kMaxSteps = 2000000;
  constexpr int kSamples = 8;
  for (long step = 0; step < kMaxSteps; ++step) {
    // Taylor coefficients of g on [t, t+h]: g⁽ᵏ⁺²⁾ = −μ₁g⁽ᵏ⁺¹⁾ − μ₂g⁽ᵏ⁾.
    std::vector<F> d(kTerms + 1, F(0, kBits));
    d[0] = g;
    d[1] = gd;
    for (int k = 2; k <= kTerms; ++k) d[static_cast<std::size_t>(k)] = -f_mu1 * d[static_cast<std::size_t>(k - 1)] - f_mu2 * d[static_cast<std::size_t>(k - 2)];
    std::vector<F> coef(kTerms + 1, F(0, kBits));
    F fact(1, kBits);
    for (int k = 0; k <= kTerms; ++k) {
      if (k > 0) fact *= k;
      coef[static_cast<std::size_t>(k)] = d[static_cast<std::size_t>(k)] / fact;
    }
    const auto p = [&](const F& tau) -> F {
      F v(0, kBits);
      for (int k = kTerms; k >= 0; --k) v = v * tau + coef[static_cast<std::size_t>(k)];
      return v;
    };
    const auto prim = [&](const F& tau) -> F {  // ∫₀^τ p (an mpf_class, not an expression of its locals)
      F v(0, kBits);
      for (int k = kTerms; k >= 0; --k) v = v * tau + coef[static_cast<std::size_t>(k)] / (k + 1);
      return v * tau;
    };
    const F p_end = p(h);
    F step_abs;
    if (sgn(g) * sgn(p_end) < 0) {  // one zero in the step: find it by bisection, integrate each sign part exactly
      F lo(0, kBits), hi = h;
      for (int it = 0; it < 240; ++it) {
        const F mid = (lo + hi) / 2;
        if (sgn(p(mid)) == sgn(g)) lo = mid; else hi = mid;
      }
      const F r = (lo + hi) / 2;
      step_abs = abs(prim(r)) + abs(prim(h) - prim(r));
    } else {
      step_abs = abs(prim(h));
    }
    // sup of e₀|g| + δ∫|g| over the step: sampled at kSamples + 1 points, plus the growth between samples
    // (|d/dt (e₀|g| + δ∫|g|)| ≤ (e₀ + δ)‖x‖ ≤ (e₀ + δ)K‖x̃‖ (1 + …)).
    const F xnorm = sqrt(g * g + gd * gd);
    for (int s = 0; s <= kSamples; ++s) {
      const F tau = h * s / kSamples;
      const F val = f_e0 * abs(p(tau)) + f_delta * (integral + abs(prim(tau)));
      if (val > sup) sup = val;
    }
    const F local = rho * xnorm;                     // truncation of the series from the computed state
    const F pointwise = local + K * state_err + rounding;  // |g − p| on the step
    err += h * pointwise;
    const F growth = (f_e0 + f_delta) * K * (xnorm + state_err) * h / kSamples + f_e0 * pointwise;
    const F sup_step_bound = sup + growth + f_delta * err;
    integral += step_abs;
    // advance the state: x̃ ← (p(h), p'(h)); its error grows by at most K·local (propagated in the 2-norm).
    F pd(0, kBits);
    for (int k = kTerms; k >= 1; --k) pd = pd * h + coef[static_cast<std::size_t>(k)] * k;
    g = p_end;
    gd = pd;
    state_err += K * (local + rounding);
    // tail: ∫_T^∞ |g| ≤ ∫ ‖x‖ ≤ 2 λ_max √(V(T)/λ_min), V(T) ≤ λ_max (‖x̃‖ + err)².
    const F x_upper = sqrt(g * g + gd * gd) + state_err;
    const F tail = 2 * lam_max * sqrt(lam_max / lam_min) * x_upper;
    out.sup_hi = std::max(out.sup_hi, (sup_step_bound).get_d());
    if (tail < integral * F(1e-24, kBits)) {
      const F lo_bound = integral - err;
      const F hi_bound = integral + err + tail;
      // A bound on the sup beyond T: e₀|g| ≤ e₀ K x_upper and δ∫|g| ≤ δ hi_bound.
      const F sup_tail = f_e0 * K * x_upper + f_delta * hi_bound;
      // outward rounding of the conversion to double: nextafter on each side.
      out.l1_lo = std::nextafter(lo_bound.get_d(), -1.0);
      out.l1_hi = std::nextafter(hi_bound.get_d(), 2.0 * hi_bound.get_d() + 1.0);
      out.sup_hi = std::nextafter(std::max(out.sup_hi, sup_tail.get_d()), 1e308);
      out.settled = true;
      return out;
    }
  }
  return out;
}

/// Theorem 1's Hurwitz condition: s² + μ₁s + μ₂ (μ₁ = β₂/β₁, μ₂ = β₃/β₁ exactly from the gains) is Hurwitz, which
/// for a monic quadratic is exactly μ₁ > 0 and μ₂ > 0 (Routh–Hurwitz).
void CheckHurwitz2(const Cert& c, const Gains& g) {
  if (!g.observer) throw Invalid(c.where + ": a hurwitz-2 certificate needs observer gains");
  RequireEqual(c, "mu1", g.beta2 / g.beta1, "beta2/beta1 of the gains");
  RequireEqual(c, "mu2", g.beta3 / g.beta1, "beta3/beta1 of the gains");
  if (ExactNumber(c, "mu1") <= 0 || ExactNumber(c, "mu2") <= 0) {
    throw Invalid(c.where + ": s^2 + mu1 s + mu2 is not Hurwitz (mu1, mu2 must be > 0)");
  }
}

/// Theorem 1 per channel: μ₁, μ₂ exactly from the observer gains; δ and e₂(0) from the file's assumptions; ‖g‖₁
/// and the sliding condition by ImpulseResponseL1.
void CheckSlidingL1(const Cert& c, const Gains& g, const Assumptions& a) {
  if (!g.observer) throw Invalid(c.where + ": a sliding-l1 certificate needs observer gains");
  if (!c.channel || *c.channel < 0 || *c.channel > 11) throw Invalid(c.where + ": a sliding-l1 certificate needs a channel 0..11");
  const std::size_t ch = static_cast<std::size_t>(*c.channel);
  const mpq_class mu1 = g.beta2 / g.beta1;
  const mpq_class mu2 = g.beta3 / g.beta1;
  RequireEqual(c, "mu1", mu1, "beta2/beta1 of the gains");
  RequireEqual(c, "mu2", mu2, "beta3/beta1 of the gains");
  RequireEqual(c, "beta1", g.beta1, "the gains' beta1");
  if (c.numbers.count("beta2") != 0) RequireEqual(c, "beta2", g.beta2, "the gains' beta2");
  if (c.numbers.count("beta3") != 0) RequireEqual(c, "beta3", g.beta3, "the gains' beta3");
  if (c.numbers.count("discriminant") != 0) RequireEqual(c, "discriminant", mu1 * mu1 - 4 * mu2, "mu1^2 - 4 mu2");
  RequireEqual(c, "delta", a.xdot2_bound[ch], "the assumptions' xdot2_bound[" + std::to_string(ch) + "]");
  RequireEqual(c, "e2_0", a.e2_initial[ch], "the assumptions' e2_initial[" + std::to_string(ch) + "]");
  const L1Result r = ImpulseResponseL1(mu1, mu2, a.e2_initial[ch], a.xdot2_bound[ch]);
  if (!r.settled) throw Invalid(c.where + ": the checker's quadrature of ||g||_1 did not converge");
  const auto it = c.numbers.find("g_l1");
  if (it == c.numbers.end()) throw Invalid(c.where + ": number g_l1 is missing");
  if (it->second.hi < mpq_class(r.l1_lo) || it->second.lo > mpq_class(r.l1_hi)) {
    throw Invalid(c.where + ": the enclosure of g_l1 is disjoint from the checker's [" + Full(r.l1_lo) + ", " +
                  Full(r.l1_hi) + "]");
  }
  // The certificate's own bound e₂(0) + δ‖g‖₁ (its enclosure), where given, must meet the checker's (the split
  // form's bound max(e₂(0) + δ·g_lobe, e₂(0)·g_tail + δ‖g‖₁) is sharper: the checker's sup bound decides it).
  if (const auto bound = c.numbers.find("bound"); bound != c.numbers.end() && c.kind == "sliding-l1") {
    const mpq_class lo = a.e2_initial[ch] + a.xdot2_bound[ch] * mpq_class(r.l1_lo);
    const mpq_class hi = a.e2_initial[ch] + a.xdot2_bound[ch] * mpq_class(r.l1_hi);
    if (bound->second.hi < lo || bound->second.lo > hi) {
      throw Invalid(c.where + ": the enclosure of bound = e2_0 + delta g_l1 is disjoint from the checker's");
    }
  }
  if (!(mpq_class(r.sup_hi) < g.beta1)) {
    throw Invalid(c.where + ": the sliding condition sup(e2_0 |g| + delta int|g|) < beta1 is not settled by the "
                            "checker's bound " + Full(r.sup_hi));
  }
}

// -------------------------------------------------------------------------------------------------------- main

Gains ReadGains(const json& j) {
  Gains g;
  const json& c = At(At(j, "gains", "file"), "controller", "gains");
  g.m = ParseRational(At(c, "m", "gains.controller"), "gains.controller.m");
  g.C = RationalList(At(c, "C", "gains.controller"), 6, "gains.controller.C");
  g.K1 = RationalList(At(c, "K1", "gains.controller"), 6, "gains.controller.K1");
  g.K2 = RationalList(At(c, "K2", "gains.controller"), 6, "gains.controller.K2");
  g.K3 = RationalList(At(c, "K3", "gains.controller"), 6, "gains.controller.K3");
  g.K4 = RationalList(At(c, "K4", "gains.controller"), 6, "gains.controller.K4");
  const json& o = At(j.at("gains"), "observer", "gains");
  if (!o.is_null()) {
    g.observer = true;
    g.l1 = ParseRational(At(o, "l1", "gains.observer"), "gains.observer.l1");
    g.l2 = ParseRational(At(o, "l2", "gains.observer"), "gains.observer.l2");
    g.beta1 = ParseRational(At(o, "beta1", "gains.observer"), "gains.observer.beta1");
    g.beta2 = ParseRational(At(o, "beta2", "gains.observer"), "gains.observer.beta2");
    g.beta3 = ParseRational(At(o, "beta3", "gains.observer"), "gains.observer.beta3");
    if (g.beta1 <= 0 || g.beta2 <= 0 || g.beta3 <= 0) throw Invalid("the observer gains beta1..beta3 must be > 0");
  }
  return g;
}

Assumptions ReadAssumptions(const json& j) {
  Assumptions a;
  const json& s = At(j, "assumptions", "file");
  a.xdot2_bound = RationalList(At(s, "xdot2_bound", "assumptions"), 12, "assumptions.xdot2_bound");
  a.e2_initial = RationalList(At(s, "e2_initial", "assumptions"), 12, "assumptions.e2_initial");
  const json& y = At(s, "gamma_dot_bound", "assumptions");
  if (!y.is_null()) a.gamma_dot_bound = RationalList(y, 6, "assumptions.gamma_dot_bound");
  return a;
}

/// @returns the exit code; prints the one line.
int Check(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cout << "unreadable: cannot open " << path << "\n";
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    json j;
    try {
      j = json::parse(text.str());
    } catch (const json::exception& e) {
      throw Unreadable(std::string("not JSON (") + e.what() + ")");
    }
    if (!j.is_object() || j.value("format", "") != "uuvsmc-certificate") throw Unreadable("not a uuvsmc certificate");
    if (j.value("version", 0) != 1) throw Unreadable("unsupported certificate version");
    const Gains gains = ReadGains(j);
    const Assumptions assumptions = ReadAssumptions(j);
    int count = 0;
    std::map<std::string, int> kinds;
    for (const json& t : At(j, "theorems", "file")) {
      const std::string theorem = At(t, "id", "theorem").get<std::string>();
      for (const json& cj : At(t, "certificates", theorem)) {
        const Cert c = ReadCert(cj, theorem);
        CheckNumbers(c);
        if (c.kind == "decomposition-lmi") {
          CheckDecomposition(c, gains);
          if (assumptions.gamma_dot_bound && c.numbers.count("Y")) {
            RequireEqual(c, "Y", (*assumptions.gamma_dot_bound)[static_cast<std::size_t>(*c.dof)],
                         "the assumptions' gamma_dot_bound[" + std::to_string(*c.dof) + "]");
          }
        } else if (c.kind == "hurwitz-2") {
          CheckHurwitz2(c, gains);
        } else if (c.kind == "sliding-l1" || c.kind == "sliding-l1-split") {
          CheckSlidingL1(c, gains, assumptions);
        } else {
          throw Invalid(c.where + ": unknown certificate kind \"" + c.kind + "\"");
        }
        CheckClaims(c);
        ++count;
        ++kinds[c.kind];
      }
    }
    std::string list;
    for (const auto& [kind, n] : kinds) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
    std::cout << "valid: " << count << " certificates" << (list.empty() ? "" : " (" + list + ")") << "\n";
    return 0;
  } catch (const Invalid& e) {
    std::cout << "invalid: " << e.what() << "\n";
    return 1;
  } catch (const Unreadable& e) {
    std::cout << "unreadable: " << e.what() << "\n";
    return 2;
  } catch (const json::exception& e) {
    std::cout << "unreadable: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cout << "usage: uuvsmc-check-certificate FILE.json\n";
    return 2;
  }
  return Check(argv[1]);
}
