#include "core/locomotion/preview_control.hpp"

#include <Eigen/Core>
#include <cmath>

namespace namo::locomotion {

using common::Status;

namespace {

using Mat4 = Eigen::Matrix<double, 4, 4>;
using Vec4 = Eigen::Matrix<double, 4, 1>;

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Status computePreviewGains(const PreviewSettings& s, PreviewGains* gains) {
  if (gains == nullptr) return Status::kInvalidArgument;
  if (!positiveFinite(s.dt) || !positiveFinite(s.comHeight) || !positiveFinite(s.gravity) ||
      !positiveFinite(s.q) || !positiveFinite(s.r) || !positiveFinite(s.horizon) ||
      !positiveFinite(s.tolerance) || s.maxIterations <= 0) {
    return Status::kInvalidArgument;
  }
  const double samples = std::floor(s.horizon / s.dt + 0.5);
  if (samples < 1.0) return Status::kInvalidArgument;
  if (samples > static_cast<double>(limits::kMaxPreviewSamples)) return Status::kCapacityExceeded;
  const std::size_t n = static_cast<std::size_t>(samples);

  const double dt = s.dt;
  const double zg = s.comHeight / s.gravity;
  // Cart-table model.
  Eigen::Matrix3d a;
  a << 1.0, dt, dt * dt / 2.0, 0.0, 1.0, dt, 0.0, 0.0, 1.0;
  const Eigen::Vector3d b(dt * dt * dt / 6.0, dt * dt / 2.0, dt);
  const Eigen::RowVector3d c(1.0, 0.0, -zg);

  // Augmented state [sum e; x]: the integrator adds p(k+1) = C A x + C B u.
  Mat4 at = Mat4::Zero();
  at(0, 0) = 1.0;
  at.block<1, 3>(0, 1) = c * a;
  at.block<3, 3>(1, 1) = a;
  Vec4 bt;
  bt(0) = c.dot(b);
  bt.tail<3>() = b;
  Vec4 it = Vec4::Zero();
  it(0) = 1.0;
  Mat4 qt = Mat4::Zero();
  qt(0, 0) = s.q;

  Mat4 p = qt;
  int iter = 0;
  bool converged = false;
  for (; iter < s.maxIterations; ++iter) {
    const Vec4 pb = p * bt;
    const double denom = s.r + bt.dot(pb);
    const Eigen::Matrix<double, 1, 4> pbTa = pb.transpose() * at;  // B'PA
    const Mat4 next = at.transpose() * p * at - (pbTa.transpose() * pbTa) / denom + qt;
    const double change = (next - p).cwiseAbs().maxCoeff();
    const double scale = next.cwiseAbs().maxCoeff();
    p = next;
    if (!std::isfinite(change) || !std::isfinite(scale)) return Status::kNotConverged;
    if (change <= s.tolerance * scale) {
      converged = true;
      ++iter;
      break;
    }
  }
  if (!converged) return Status::kNotConverged;

  const Vec4 pb = p * bt;
  const double denom = s.r + bt.dot(pb);
  const Eigen::Matrix<double, 1, 4> k = (pb.transpose() * at) / denom;  // [Gi, Gx]
  const Mat4 ac = at - bt * k;
  // Preview gains: Gd(1) = -Gi, X(1) = -Ac' P I, Gd(l) = B' X(l-1) / denom,
  // X(l) = Ac' X(l-1). Stored as Gp = -Gd.
  Vec4 x = -(ac.transpose() * p * it);
  gains->gp[0] = k(0);
  for (std::size_t j = 1; j < n; ++j) {
    gains->gp[j] = -bt.dot(x) / denom;
    x = ac.transpose() * x;
  }
  for (std::size_t j = n; j < limits::kMaxPreviewSamples; ++j) gains->gp[j] = 0.0;
  gains->dt = dt;
  gains->comHeight = s.comHeight;
  gains->gravity = s.gravity;
  gains->gi = k(0);
  gains->gx[0] = k(1);
  gains->gx[1] = k(2);
  gains->gx[2] = k(3);
  gains->count = n;
  gains->iterations = iter;
  return Status::kOk;
}

Status PreviewController::reset(const PreviewGains* gains, geometry::Vec2 com_world,
                                geometry::Vec2 zmpNow) {
  if (gains == nullptr || gains->count == 0 || gains->count > limits::kMaxPreviewSamples) {
    return Status::kInvalidArgument;
  }
  if (!geometry::isFinite(com_world) || !geometry::isFinite(zmpNow)) return Status::kInvalidArgument;
  m_gains = gains;
  m_state = CartState{};
  m_state.x[0] = com_world.x;
  m_state.y[0] = com_world.y;
  m_errorSumX = 0.0;
  m_errorSumY = 0.0;
  m_head = 0;
  for (std::size_t i = 0; i <= gains->count; ++i) m_ring[i] = zmpNow;
  return Status::kOk;
}

Status PreviewController::setReference(std::size_t i, geometry::Vec2 zmp_world) {
  if (m_gains == nullptr) return Status::kInvalidArgument;
  if (i > m_gains->count) return Status::kOutOfRange;
  if (!geometry::isFinite(zmp_world)) return Status::kInvalidArgument;
  m_ring[(m_head + i) % (m_gains->count + 1)] = zmp_world;
  return Status::kOk;
}

geometry::Vec2 PreviewController::modelZmp() const {
  const double zg = m_gains != nullptr ? m_gains->comHeight / m_gains->gravity : 0.0;
  return {m_state.x[0] - zg * m_state.x[2], m_state.y[0] - zg * m_state.y[2]};
}

geometry::Vec2 PreviewController::reference() const { return m_ring[m_head]; }

void PreviewController::tick(geometry::Vec2 zmpFuture) {
  if (m_gains == nullptr) return;
  const PreviewGains& g = *m_gains;
  const std::size_t len = g.count + 1;
  const geometry::Vec2 p = modelZmp();
  const geometry::Vec2 r = m_ring[m_head];
  m_errorSumX += p.x - r.x;
  m_errorSumY += p.y - r.y;
  double previewX = 0.0;
  double previewY = 0.0;
  // Two straight runs over the ring instead of a modulo per sample.
  std::size_t idx = m_head + 1;
  for (std::size_t j = 0; j < g.count; ++j, ++idx) {
    if (idx == len) idx = 0;
    previewX += g.gp[j] * m_ring[idx].x;
    previewY += g.gp[j] * m_ring[idx].y;
  }
  const double ux = -g.gi * m_errorSumX -
                    (g.gx[0] * m_state.x[0] + g.gx[1] * m_state.x[1] + g.gx[2] * m_state.x[2]) +
                    previewX;
  const double uy = -g.gi * m_errorSumY -
                    (g.gx[0] * m_state.y[0] + g.gx[1] * m_state.y[1] + g.gx[2] * m_state.y[2]) +
                    previewY;
  const double dt = g.dt;
  const auto step = [dt](double* s, double u) {
    const double c = s[0] + dt * s[1] + dt * dt / 2.0 * s[2] + dt * dt * dt / 6.0 * u;
    const double v = s[1] + dt * s[2] + dt * dt / 2.0 * u;
    const double acc = s[2] + dt * u;
    s[0] = c;
    s[1] = v;
    s[2] = acc;
  };
  step(m_state.x, ux);
  step(m_state.y, uy);
  // r(k) leaves, r(k+N+1) takes its slot.
  m_ring[m_head] = zmpFuture;
  m_head = m_head + 1 == len ? 0 : m_head + 1;
}

}  // namespace namo::locomotion
