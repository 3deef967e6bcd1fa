// Arm kinematics: forward kinematics of the joint chain, damped least-squares reaching.
#include <Eigen/Dense>

#include "agent.h"

namespace somod::runtime {

Iso3 palmPose(const ArmModel& arm, const Iso3& body, const std::vector<double>& q,
              std::vector<Vec3>* origins, std::vector<Vec3>* axes) {
  Iso3 t = body;
  t.translate(arm.shoulder);
  if (origins != nullptr) origins->clear();
  if (axes != nullptr) axes->clear();
  for (std::size_t i = 0; i < arm.joints.size(); ++i) {
    const JointModel& j = arm.joints[i];
    t.translate(j.offset);
    if (origins != nullptr) origins->push_back(t.translation());
    if (axes != nullptr) axes->push_back(t.linear() * j.axis);
    t.rotate(Eigen::AngleAxisd(i < q.size() ? q[i] : 0.0, j.axis));
  }
  t.translate(arm.tool);
  return t;
}

std::vector<Vec3> armPoints(const ArmModel& arm, const Iso3& body, const std::vector<double>& q) {
  std::vector<Vec3> origins;
  const Iso3 palm = palmPose(arm, body, q, &origins);
  std::vector<Vec3> points{body * arm.shoulder};
  for (const Vec3& o : origins)
    if ((o - points.back()).norm() > 1e-6) points.push_back(o);
  points.push_back(palm.translation());
  return points;
}

namespace {

// One prioritised step: palm position first, pointing direction in the null space of the
// position task, joint-limit avoidance in what is left. Joints in `locked` do not move.
// Returns the position part and the rest apart, so the caller can spend the joints' speed
// on position first.
std::pair<Eigen::VectorXd, Eigen::VectorXd> solve(const Eigen::MatrixXd& Jp,
                                                  const Eigen::MatrixXd& Jo, const Vec3& ep,
                                                  const Vec3& eo, const Eigen::VectorXd& centring,
                                                  const std::vector<bool>& locked, bool orient) {
  constexpr double kDamping = 0.05;  // lambda of the damped least squares
  const Eigen::Index n = Jp.cols();
  Eigen::MatrixXd P = Jp, O = Jo;
  for (Eigen::Index i = 0; i < n; ++i)
    if (locked[static_cast<std::size_t>(i)]) {
      P.col(i).setZero();
      O.col(i).setZero();
    }
  const Eigen::Matrix3d damp = kDamping * kDamping * Eigen::Matrix3d::Identity();
  const Eigen::MatrixXd Ppinv = P.transpose() * (P * P.transpose() + damp).inverse();
  const Eigen::VectorXd position = Ppinv * ep;
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n) - Ppinv * P;
  if (orient) {
    const Eigen::MatrixXd ON = O * N;
    const Eigen::MatrixXd ONpinv = ON.transpose() * (ON * ON.transpose() + damp).inverse();
    rest = N * (ONpinv * (eo - O * position));
    N = N * (Eigen::MatrixXd::Identity(n, n) - ONpinv * ON);
  }
  Eigen::VectorXd c = centring;
  for (Eigen::Index i = 0; i < n; ++i)
    if (locked[static_cast<std::size_t>(i)]) c[i] = 0;
  rest += N * c;
  return {position, rest};
}

// The largest s in [0, 1] with |base + s * extra| within rate for every joint.
double fit(const Eigen::VectorXd& base, const Eigen::VectorXd& extra,
           const std::vector<double>& rate) {
  double s = 1.0;
  for (Eigen::Index i = 0; i < base.size(); ++i) {
    const double r = rate[static_cast<std::size_t>(i)];
    const double e = extra[i];
    if (std::abs(base[i] + s * e) <= r || e == 0.0) continue;
    const double bound = ((e > 0 ? r : -r) - base[i]) / e;
    s = std::clamp(std::min(s, bound), 0.0, 1.0);
  }
  return s;
}

}  // namespace

double reachStep(const ArmModel& arm, const Iso3& body, std::vector<double>& q, const Vec3& target,
                 const Vec3& direction, double dt) {
  // Task priority, so that pointing never pulls the palm away from its target and keeping
  // joints off their limits never spoils either. A joint that would pass a limit is held
  // there and the step solved again without it.
  constexpr int kIterations = 3;     // sub-steps per tick: smoother and better converged
  constexpr double kCentring = 0.1;  // gain toward mid-range, in the null space
  const std::size_t n = arm.joints.size();
  const auto ni = static_cast<Eigen::Index>(n);
  const bool orient = direction.squaredNorm() > 1e-12;
  const Vec3 dir = orient ? Vec3(direction.normalized()) : Vec3::Zero();
  std::vector<Vec3> origins, axes;
  for (int it = 0; it < kIterations; ++it) {
    const Iso3 palm = palmPose(arm, body, q, &origins, &axes);
    const Vec3 p = palm.translation();
    const Vec3 a = palm.linear() * Vec3::UnitX();
    Eigen::MatrixXd Jp(3, ni), Jo(3, ni);
    Eigen::VectorXd centring(ni);
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = static_cast<Eigen::Index>(i);
      Jp.col(c) = axes[i].cross(p - origins[i]);
      Jo.col(c) = axes[i].cross(a);
      const JointModel& j = arm.joints[i];
      const double half = std::max(0.5 * (j.max - j.min), 1e-6);
      centring[c] = kCentring * (0.5 * (j.min + j.max) - q[i]) / half;
    }
    std::vector<bool> locked(n, false);
    std::vector<double> rate(n);
    for (std::size_t i = 0; i < n; ++i) rate[i] = arm.joints[i].speed * dt / kIterations;
    Eigen::VectorXd dq;
    for (int pass = 0; pass < 4; ++pass) {
      auto [position, rest] = solve(Jp, Jo, target - p, dir - a, centring, locked, orient);
      // The joints' speed goes to the position first; pointing gets what is left.
      const double s = fit(Eigen::VectorXd::Zero(ni), position, rate);
      dq = s * position;
      dq += fit(dq, rest, rate) * rest;
      bool again = false;
      for (std::size_t i = 0; i < n; ++i) {
        const JointModel& j = arm.joints[i];
        const double next = q[i] + dq[static_cast<Eigen::Index>(i)];
        if (!locked[i] && (next < j.min || next > j.max)) {
          locked[i] = true;
          again = true;
        }
      }
      if (!again) break;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const JointModel& j = arm.joints[i];
      q[i] = std::clamp(q[i] + (locked[i] ? 0.0 : dq[static_cast<Eigen::Index>(i)]), j.min, j.max);
    }
  }
  return (palmPose(arm, body, q).translation() - target).norm();
}

}  // namespace somod::runtime
