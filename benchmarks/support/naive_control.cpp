// The naive transcription (see naive_control.hpp). Written from docs/equations.md, independently of src/.
#include "naive_control.hpp"

#include <cmath>
#include <numbers>

namespace uuvsmc::bench::naive {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd Skew(const VectorXd& a) {
  MatrixXd s(3, 3);
  s << 0.0, -a(2), a(1), a(2), 0.0, -a(0), -a(1), a(0), 0.0;
  return s;
}

VectorXd Cross(const VectorXd& a, const VectorXd& b) { return Skew(a) * b; }

double Sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

VectorXd Sign(const VectorXd& v) {
  VectorXd out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out(i) = Sign(v(i));
  return out;
}

// ⌈x⌋^a = |x|^a sgn(x)
VectorXd SignedPower(const VectorXd& v, double a) {
  VectorXd out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out(i) = std::pow(std::abs(v(i)), a) * Sign(v(i));
  return out;
}

// Fossen's ssa: the angle in [−π, π) as mod(x + π, 2π) − π (MSS GNC/ssa.m); the library's (−π, π] differs only
// at exactly ±π, which no benchmark sample reaches.
double Ssa(double x) {
  constexpr double kPi = std::numbers::pi;
  double y = std::fmod(x + kPi, 2.0 * kPi);
  if (y < 0.0) y += 2.0 * kPi;
  return y - kPi;
}

VectorXd PoseError(const VectorXd& eta, const VectorXd& eta_ref) {
  VectorXd e = eta - eta_ref;
  for (int i = 3; i < 6; ++i) e(i) = Ssa(e(i));
  return e;
}

// R(Θ) = R_z(ψ) R_y(θ) R_x(φ)   [Paper, Eq. (5)]
MatrixXd Rotation(const VectorXd& eta) {
  const double phi = eta(3), theta = eta(4), psi = eta(5);
  MatrixXd rx(3, 3), ry(3, 3), rz(3, 3);
  rx << 1, 0, 0, 0, std::cos(phi), -std::sin(phi), 0, std::sin(phi), std::cos(phi);
  ry << std::cos(theta), 0, std::sin(theta), 0, 1, 0, -std::sin(theta), 0, std::cos(theta);
  rz << std::cos(psi), -std::sin(psi), 0, std::sin(psi), std::cos(psi), 0, 0, 0, 1;
  return rz * ry * rx;
}

// T(Θ)   docs/equations.md §2
MatrixXd EulerRate(const VectorXd& eta) {
  const double phi = eta(3), theta = eta(4);
  MatrixXd t(3, 3);
  t << 1, std::sin(phi) * std::tan(theta), std::cos(phi) * std::tan(theta),  //
      0, std::cos(phi), -std::sin(phi),                                      //
      0, std::sin(phi) / std::cos(theta), std::cos(phi) / std::cos(theta);
  return t;
}

}  // namespace

MatrixXd Jacobian(const VectorXd& eta) {
  MatrixXd j = MatrixXd::Zero(6, 6);
  j.block(0, 0, 3, 3) = Rotation(eta);
  j.block(3, 3, 3, 3) = EulerRate(eta);
  return j;
}

// J̇ = blockdiag(R S(ω), Ṫ), Ṫ = ∂T/∂φ φ̇ + ∂T/∂θ θ̇, Θ̇ = T ω   docs/equations.md §2
MatrixXd JacobianDerivative(const VectorXd& eta, const VectorXd& nu) {
  const double phi = eta(3), theta = eta(4);
  const VectorXd omega = nu.segment(3, 3);
  const VectorXd theta_dot = EulerRate(eta) * omega;
  const double dphi = theta_dot(0), dtheta = theta_dot(1);
  const double c2 = std::cos(theta) * std::cos(theta);
  MatrixXd t_phi(3, 3), t_theta(3, 3);  // ∂T/∂φ, ∂T/∂θ
  t_phi << 0, std::cos(phi) * std::tan(theta), -std::sin(phi) * std::tan(theta),  //
      0, -std::sin(phi), -std::cos(phi),                                          //
      0, std::cos(phi) / std::cos(theta), -std::sin(phi) / std::cos(theta);
  t_theta << 0, std::sin(phi) / c2, std::cos(phi) / c2,  //
      0, 0, 0,                                           //
      0, std::sin(phi) * std::sin(theta) / c2, std::cos(phi) * std::sin(theta) / c2;
  MatrixXd jd = MatrixXd::Zero(6, 6);
  jd.block(0, 0, 3, 3) = Rotation(eta) * Skew(omega);
  jd.block(3, 3, 3, 3) = t_phi * dphi + t_theta * dtheta;
  return jd;
}

Model::Model(const model::VehicleParams& params) : p_(params) {
  // M_RB = [m I, −m S(r_G); m S(r_G), I_g − m S(r_G)²], M = M_RB + M_A   [Fossen 2011, Eq. (3.44)], [Paper, Eq. (8)]
  const MatrixXd s = Skew(VectorXd(p_.r_g));
  m_ = MatrixXd::Zero(6, 6);
  m_.block(0, 0, 3, 3) = p_.mass * MatrixXd::Identity(3, 3);
  m_.block(0, 3, 3, 3) = -p_.mass * s;
  m_.block(3, 0, 3, 3) = p_.mass * s;
  m_.block(3, 3, 3, 3) = MatrixXd(p_.inertia_cg) - p_.mass * s * s;
  m_ += MatrixXd(p_.added_mass);
  m_inv_ = m_.inverse();
}

VectorXd Model::F(const VectorXd& nu, const VectorXd& eta) const {
  // C(ν) = m2c(M, ν)   [Fossen 2011, Eq. (6.43)]
  const VectorXd a = m_.block(0, 0, 3, 3) * nu.segment(0, 3) + m_.block(0, 3, 3, 3) * nu.segment(3, 3);
  const VectorXd b = m_.block(3, 0, 3, 3) * nu.segment(0, 3) + m_.block(3, 3, 3, 3) * nu.segment(3, 3);
  MatrixXd c = MatrixXd::Zero(6, 6);
  c.block(0, 3, 3, 3) = -Skew(a);
  c.block(3, 0, 3, 3) = -Skew(a);
  c.block(3, 3, 3, 3) = -Skew(b);
  // D(ν) = D_L + diag(d_N,i |ν_i|)   [Paper, Sec. 5.1]
  MatrixXd d = MatrixXd(p_.linear_damping);
  d.diagonal() += VectorXd(p_.quadratic_damping).cwiseProduct(nu.cwiseAbs());
  // g(η) = −[f_g + f_b; r_G × f_g + r_B × f_b], f_g = Rᵀ[0, 0, W], f_b = −Rᵀ[0, 0, B]   [Fossen 2011, Eq. (4.6)]
  VectorXd ez = VectorXd::Zero(3);
  ez(2) = 1.0;
  const MatrixXd rt = Rotation(eta).transpose();
  const VectorXd fg = rt * (p_.weight * ez);
  const VectorXd fb = -(rt * (p_.buoyancy * ez));
  VectorXd g(6);
  g.segment(0, 3) = -(fg + fb);
  g.segment(3, 3) = -(Cross(VectorXd(p_.r_g), fg) + Cross(VectorXd(p_.r_b), fb));
  return c * nu + d * nu + g;  // f(ν, η)   [Paper, Eq. (9)]
}

void Observer::Reset(const VectorXd& eta0, const VectorXd& v_r0) {
  eta_hat_ = eta0;
  v_r_hat_ = v_r0;
  v_f_hat_ = VectorXd::Zero(6);
  tau_md_hat_ = VectorXd::Zero(6);
  int_eta_ = VectorXd::Zero(6);
  int_v_ = VectorXd::Zero(6);
  v_f_hat_dot_ = VectorXd::Zero(6);
}

void Observer::Step(const VectorXd& eta, const VectorXd& v_r, const VectorXd& tau_applied, double dt) {
  // [Paper, Eq. (12)], component form of docs/equations.md §5.2; forward Euler.
  const VectorXd e_eta = PoseError(eta, eta_hat_);
  const VectorXd e_v = v_r - v_r_hat_;
  const VectorXd sgn_eta = Sign(e_eta);
  const VectorXd sgn_v = Sign(e_v);
  const VectorXd eta_hat_dot = Jacobian(eta_hat_) * v_r_hat_ + v_f_hat_ + g_.l1 * e_eta + g_.beta1 * sgn_eta;
  const VectorXd v_r_hat_dot = model_.MInverse() * (tau_applied - model_.F(v_r_hat_, eta_hat_)) + tau_md_hat_ +
                               g_.l1 * e_v + g_.beta1 * sgn_v;
  const VectorXd v_f_hat_dot = g_.l2 * e_eta + g_.beta2 * sgn_eta + g_.beta3 * int_eta_;
  const VectorXd tau_md_hat_dot = g_.l2 * e_v + g_.beta2 * sgn_v + g_.beta3 * int_v_;
  eta_hat_ = eta_hat_ + dt * eta_hat_dot;
  v_r_hat_ = v_r_hat_ + dt * v_r_hat_dot;
  v_f_hat_ = v_f_hat_ + dt * v_f_hat_dot;
  tau_md_hat_ = tau_md_hat_ + dt * tau_md_hat_dot;
  int_eta_ = int_eta_ + dt * sgn_eta;
  int_v_ = int_v_ + dt * sgn_v;
  v_f_hat_dot_ = v_f_hat_dot;
}

void Controller::Reset(const VectorXd& first_v_f_hat_dot) {
  zeta_ = VectorXd::Zero(6);
  filter_ = first_v_f_hat_dot;
}

VectorXd Controller::Compute(const VectorXd& eta, const VectorXd& v_r, const VectorXd& eta_d,
                             const VectorXd& eta_d_dot, const VectorXd& eta_d_ddot, const VectorXd& v_f_hat,
                             const VectorXd& tau_md_hat, const VectorXd& v_f_hat_dot, double dt) {
  const MatrixXd j = Jacobian(eta);
  const MatrixXd j_inv = j.inverse();  // numeric 6×6 inverse
  const MatrixXd j_dot = JacobianDerivative(eta, v_r);
  const VectorXd c = g_.C, k1 = g_.K1, k2 = g_.K2, k3 = g_.K3, k4 = g_.K4;
  const VectorXd e = PoseError(eta, eta_d);                      // [Paper, Eq. (34)]
  const VectorXd e_dot_hat = j * v_r + v_f_hat - eta_d_dot;      // [Paper, Eq. (35)]
  const VectorXd s = e_dot_hat + c.cwiseProduct(e);              // [Paper, Eqs. (36)–(37)]
  // Low-pass of v̂̇_f: y ← y + (1 − e^(−Δt/T_f)) (x − y)   docs/equations.md §6.2 item 2
  filter_ = filter_ + (1.0 - std::exp(-dt / g_.vf_dot_filter_time_constant)) * (v_f_hat_dot - filter_);
  const double a1 = (g_.m - 1.0) / g_.m;
  const double a2 = (g_.m - 2.0) / g_.m;
  const VectorXd reaching = k1.cwiseProduct(SignedPower(s, a1)) + k2.cwiseProduct(s);
  const VectorXd bracket = j_dot * v_r + filter_ - eta_d_ddot + c.cwiseProduct(e_dot_hat) + reaching + zeta_;
  const VectorXd tau = model_.F(v_r, eta) - model_.M() * tau_md_hat - model_.M() * j_inv * bracket;  // (41)
  zeta_ = zeta_ + dt * (k3.cwiseProduct(SignedPower(s, a2)) + k4.cwiseProduct(s));
  return tau;
}

Allocator::Allocator(const model::ThrusterLayout& layout)
    : b_(layout.configuration()), min_(layout.min_thrust()), max_(layout.max_thrust()) {
  VectorXd w_inv(b_.cols());
  for (Eigen::Index i = 0; i < b_.cols(); ++i) w_inv(i) = 1.0 / layout.thrusters()[static_cast<std::size_t>(i)].weight;
  const Eigen::MatrixXd w_inv_bt = w_inv.asDiagonal() * b_.transpose();
  b_pinv_ = w_inv_bt * (b_ * w_inv_bt).inverse();  // B_W⁺ = W⁻¹Bᵀ (B W⁻¹ Bᵀ)⁻¹
}

void Allocator::Allocate(const VectorXd& tau, VectorXd* u, VectorXd* tau_applied) const {
  *u = b_pinv_ * tau;
  for (Eigen::Index i = 0; i < u->size(); ++i) (*u)(i) = std::min(max_(i), std::max(min_(i), (*u)(i)));
  *tau_applied = b_ * *u;
}

}  // namespace uuvsmc::bench::naive
