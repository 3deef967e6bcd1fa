// An agent's visual memory fused over ticks (perception.md, "The visual memory").
#include "percept_memory.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace somod::runtime::memory {

namespace {

constexpr double kSamePlace = 0.01;   // metres: percepts this close are one
constexpr double kSameObject = 0.15;  // metres: a measurement this near a percept is of it
constexpr double kDrift = 0.05;       // m/√s: how fast a percept's place is believed to wander
constexpr double kDisparityShare = 0.25;  // of a region's error (half a pixel): an eighth
constexpr double kGate = 16.27;           // χ² of 3 degrees of freedom at 0.999
constexpr double kFloorGate = 13.82;      // χ² of 2 degrees of freedom at 0.999
constexpr double kLeastAlongRay = 0.03;   // metres: the sub-pixel disparity's floor, measured
constexpr double kLookDoubt = 0.01;       // of a look's probability, spread over the classes
constexpr double kEvidenceSpan = 9.0;     // nats: no class falls further behind the best

template <typename Matrix>
bool positiveDefinite(const Eigen::LDLT<Matrix>& ldlt) {
  return ldlt.info() == Eigen::Success && ldlt.isPositive() && ldlt.vectorD().minCoeff() > 0.0;
}

// d² of a difference under a covariance; infinite when the covariance is singular (two
// exact places: the oracle's, or percepts from before covariances).
template <typename Vector, typename Matrix>
double mahalanobis2(const Vector& difference, const Matrix& covariance) {
  const Eigen::LDLT<Matrix> ldlt(covariance);
  if (!positiveDefinite(ldlt))
    return difference.squaredNorm() == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return difference.dot(ldlt.solve(difference));
}

// d² of a difference under a covariance, on the floor alone (x and y) when `floorOnly`.
double distance2(const Vec3& difference, const Mat3& covariance, bool floorOnly) {
  if (!floorOnly) return mahalanobis2(difference, covariance);
  return mahalanobis2(Eigen::Vector2d(difference.head<2>()),
                      Eigen::Matrix2d(covariance.topLeftCorner<2, 2>()));
}

bool within(const Vec3& difference, const Mat3& covariance, bool floorOnly) {
  return distance2(difference, covariance, floorOnly) <= (floorOnly ? kFloorGate : kGate);
}

void age(Percept& p, double now) {
  const double dt = std::max(0.0, now - p.seenAt);
  p.covariance.diagonal().array() += kDrift * kDrift * dt;
  p.seenAt = now;
}

// Percepts of one object seen twice (or moved onto one place): the one classified last is
// kept (they are sorted so), with the more precise place of the two.
void merge(std::vector<Percept>& out, bool floorOnly) {
  std::stable_sort(out.begin(), out.end(), [](const Percept& x, const Percept& y) {
    return x.classifiedAt > y.classifiedAt;
  });
  std::vector<Percept> kept;
  for (const Percept& p : out) {
    const auto same = std::find_if(kept.begin(), kept.end(), [&](const Percept& k) {
      const Vec3 d = k.position - p.position;
      return d.norm() < kSamePlace || within(d, k.covariance + p.covariance, floorOnly);
    });
    if (same == kept.end()) {
      kept.push_back(p);
    } else if (p.covariance.trace() < same->covariance.trace()) {
      same->position = p.position;
      same->covariance = p.covariance;
      same->distance = p.distance;
    }
  }
  out = std::move(kept);
}

// The Kalman update of a measurement H x with noise R, H the first N rows of the identity
// (N = 2: the floor's, whose height then moves only as far as it correlates with them);
// false when H (P + R) Hᵀ is not positive definite.
template <int N>
bool update(Percept& p, const Measurement& m) {
  using MatN = Eigen::Matrix<double, N, N>;
  const Eigen::Matrix<double, N, 3> h = Eigen::Matrix<double, N, 3>::Identity();
  const MatN s = h * (p.covariance + m.covariance) * h.transpose();
  const Eigen::LDLT<MatN> ldlt(s);
  if (!positiveDefinite(ldlt)) return false;
  const Eigen::Matrix<double, 3, N> gain =
      p.covariance * h.transpose() * ldlt.solve(MatN::Identity());
  p.position += gain * (h * (m.position - p.position));
  const Mat3 updated = (Mat3::Identity() - gain * h) * p.covariance;
  p.covariance = 0.5 * (updated + updated.transpose());  // symmetric against rounding
  return true;
}

}  // namespace

int matching(const std::vector<Percept>& memory, const Measurement& m) {
  int best = -1;
  double bestD2 = std::numeric_limits<double>::infinity();
  const double gate = m.floorOnly ? kFloorGate : kGate;
  for (std::size_t i = 0; i < memory.size(); ++i) {
    const Percept& p = memory[i];
    const double d2 = distance2(m.position - p.position, p.covariance + m.covariance, m.floorOnly);
    if (d2 <= gate && (best < 0 || d2 < bestD2)) {
      best = static_cast<int>(i);
      bestD2 = d2;
    }
  }
  return best;
}

std::vector<double> lookEvidence(const Prediction& prediction, const std::vector<int>& classMap,
                                 std::size_t classes) {
  std::vector<double> e;
  const std::vector<double>& probabilities = prediction.probabilities;
  if (classes == 0 || classMap.empty() || probabilities.size() != classMap.size()) return e;
  // A look whose best class is one this world does not have says nothing of its classes.
  const std::size_t top = static_cast<std::size_t>(
      std::max_element(probabilities.begin(), probabilities.end()) - probabilities.begin());
  if (classMap[top] < 0 || static_cast<std::size_t>(classMap[top]) >= classes) return e;
  const double share = kLookDoubt / static_cast<double>(classMap.size());
  e.assign(classes, std::log(share));  // a class of the world the model does not know
  for (std::size_t c = 0; c < classMap.size(); ++c) {
    const int world = classMap[c];
    if (world < 0 || static_cast<std::size_t>(world) >= classes) continue;
    const double probability = std::clamp(probabilities[c], 0.0, 1.0);
    e[static_cast<std::size_t>(world)] = std::log((1.0 - kLookDoubt) * probability + share);
  }
  return e;
}

void fuseEvidence(Percept& p, const Percept* prior, double minimum) {
  const bool priorHas = prior != nullptr && !prior->evidence.empty() &&
                        (p.evidence.empty() || prior->evidence.size() == p.evidence.size());
  if (p.evidence.empty() && !priorHas) return;
  // A look that tells nothing of the world's classes leaves the prior's class as it was.
  if (p.evidence.empty()) p.evidence.assign(prior->evidence.size(), 0.0);
  if (priorHas)
    for (std::size_t c = 0; c < p.evidence.size(); ++c) {
      const double e = prior->evidence[c];  // as remembered: at worst the floor
      p.evidence[c] += std::isfinite(e) ? std::clamp(e, -kEvidenceSpan, 0.0) : -kEvidenceSpan;
    }
  const auto top = std::max_element(p.evidence.begin(), p.evidence.end());
  const double best = *top;
  const int index = static_cast<int>(top - p.evidence.begin());
  double sum = 0.0;
  for (double& e : p.evidence) {
    e = std::max(e - best, -kEvidenceSpan);
    sum += std::exp(e);
  }
  p.confidence = 1.0 / sum;
  p.classIndex = p.confidence >= minimum ? index : -1;
}

double largestDeviation(const Mat3& covariance) {
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(covariance, Eigen::EigenvaluesOnly);  // closed form: 3 x 3
  return std::sqrt(std::max(0.0, solver.eigenvalues().maxCoeff()));
}

Measurement measured(const Vec3& eye, const Vec3& at, double alongRay, double across, double height,
                     double looseAlongRay) {
  Vec3 u = at - eye;
  u = u.norm() > 1e-9 ? Vec3(u.normalized()) : Vec3(Vec3::UnitX());
  Vec3 h = u.cross(Vec3::UnitZ());
  if (h.norm() < 1e-6) h = u.cross(Vec3::UnitX());  // looking straight down or up
  h.normalize();
  const Vec3 v = h.cross(u);
  const Mat3 sideways = across * across * h * h.transpose() + height * height * v * v.transpose();
  const auto withAlong = [&](double sd) {
    const Mat3 c = sd * sd * u * u.transpose() + sideways;
    return Mat3(0.5 * (c + c.transpose()));  // exactly symmetric: six numbers say it all
  };
  Measurement m;
  m.position = at;
  m.covariance = withAlong(alongRay);
  m.loose = looseAlongRay > alongRay ? withAlong(looseAlongRay) : m.covariance;
  return m;
}

Measurement ofRegion(const Region& region, const Vec3& eye, double focal, bool strip) {
  const double pixel = region.depth / focal;  // metres per pixel at its depth
  Measurement m =
      measured(eye, region.position, std::max(kLeastAlongRay, kDisparityShare * region.error),
               pixel, pixel, std::max(kLeastAlongRay, region.error));
  m.floorOnly = strip;
  return m;
}

bool near(const Percept& p, const Measurement& m) {
  const Vec3 d = m.position - p.position;
  return d.norm() < kSameObject || within(d, p.covariance + m.loose, m.floorOnly);
}

void takeIn(Percept& p, const Measurement& m, double now) {
  age(p, now);
  if (!(m.floorOnly ? update<2>(p, m) : update<3>(p, m))) {
    p.position = m.position;  // two exact places (the oracle's): the newer
    p.covariance = m.covariance;
  }
}

void remember(const Look& look, const std::optional<Percept>& seen, int prior, bool fovealPlace,
              const Vec3& eye, double focal, bool strip, double now, std::vector<Percept>& out) {
  // Each region of the overview is taken in by the percept it matches best; the others it is
  // near are still seen. The attended region is left to the look's percept, made of it.
  for (std::size_t i = 0; i < look.regions.size(); ++i) {
    if (seen && static_cast<int>(i) == look.focus) continue;
    const Measurement m = ofRegion(look.regions[i], eye, focal, strip);
    const int index = matching(out, m);
    Percept* best = index >= 0 ? &out[static_cast<std::size_t>(index)] : nullptr;
    for (Percept& p : out)
      if (&p != best && near(p, m)) age(p, now);
    if (best == nullptr) continue;
    takeIn(*best, m, now);
    best->distance = (best->position - eye).norm();
  }
  if (seen) {
    // The look's percept replaces those of its place; the place is both its own and that of
    // the one it matched when the look was made (whose class evidence it took in): regions
    // taken in above do not reorder the memory.
    Percept p = *seen;
    const bool attended = look.focus >= 0 && look.focus < static_cast<int>(look.regions.size());
    Measurement m;  // the look's, as attendRegion() made it
    if (fovealPlace || !attended) {
      m.position = p.position;
      m.covariance = m.loose = p.covariance;
    } else {
      m = ofRegion(look.regions[static_cast<std::size_t>(look.focus)], eye, focal, strip);
    }
    if (prior >= 0 && prior < static_cast<int>(out.size())) {
      Percept fused = out[static_cast<std::size_t>(prior)];
      takeIn(fused, m, now);
      p.position = fused.position;
      p.covariance = fused.covariance;
    }
    p.distance = (p.position - eye).norm();
    out.erase(std::remove_if(out.begin(), out.end(), [&](const Percept& q) { return near(q, m); }),
              out.end());
    // An unknown look is kept when it has evidence: the next looks at it add to it.
    if (p.classIndex >= 0 || !p.evidence.empty()) out.push_back(p);
  }
  merge(out, strip);
  for (Percept& p : out) p.error = largestDeviation(p.covariance);  // derived: set once here
  std::stable_sort(out.begin(), out.end(),
                   [](const Percept& x, const Percept& y) { return x.distance < y.distance; });
}

}  // namespace somod::runtime::memory
