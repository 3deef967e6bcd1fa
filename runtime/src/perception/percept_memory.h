// An agent's visual memory as a tracker (perception.md, "The visual memory"): each percept's
// place has a covariance, and the regions of later ticks and the looks that see it again are
// fused into it by a Kalman update with a static model, or replace it when they are too far
// off for the same place (the object moved).
#pragma once

#include <optional>
#include <vector>

#include "somod/runtime/classifier.h"
#include "somod/runtime/perception.h"
#include "somod/runtime/state.h"

namespace somod::runtime::memory {

using Mat3 = Eigen::Matrix3d;

/// A measured place: where a region or a look put an object, and how sure that is.
struct Measurement {
  Vec3 position = Vec3::Zero();    ///< world, metres
  Mat3 covariance = Mat3::Zero();  ///< world, square metres
  /// A strip's region: its row crosses the object at the height the eyes point at, not at
  /// its centre, so it tells where the object stands on the floor and nothing of its height.
  bool floorOnly = false;
  /// The covariance near() tests with (square metres): a region's with its stereo error for
  /// half a pixel of disparity along the ray (what the strips' stereo may be off by when it
  /// mismatches), the covariance itself else.
  Mat3 loose = Mat3::Zero();
};

/// A measurement at `at` seen from `eye`: standard deviations `alongRay` on the line of
/// sight, `across` horizontally across it and `height` across it in height (metres); its
/// loose covariance has `looseAlongRay` on the line of sight where that is larger.
Measurement measured(const Vec3& eye, const Vec3& at, double alongRay, double across, double height,
                     double looseAlongRay = 0.0);

/// A region of an overview: a quarter of its stereo error (an eighth of a pixel of
/// disparity, at least 3 cm) along the ray, a pixel across and a pixel in height; a strip's
/// (`strip`) is floorOnly.
Measurement ofRegion(const Region& region, const Vec3& eye, double focal, bool strip);

/// The square root of a covariance's largest eigenvalue, metres.
double largestDeviation(const Mat3& covariance);

/// Whether a measurement may be of the percept's object, if not precisely enough to take in:
/// within 0.15 m of it, or matching it under its loose covariance (a region off along the
/// ray by a mismatch of stereo, but not another object beside it). A region near a percept
/// keeps it (and counts as known to attention); a look's percept replaces those it is near.
bool near(const Percept& p, const Measurement& m);

/// Takes a measurement of its object into the percept at time `now` (seconds): its
/// covariance first grows for the time since it was last seen, then the two are fused (a
/// Kalman update). Sets seenAt to `now`; not the error nor the distance (remember() does).
void takeIn(Percept& p, const Measurement& m, double now);

/// The index of the percept of `memory` a measurement matches with the smallest d², or -1.
int matching(const std::vector<Percept>& memory, const Measurement& m);

/// A look's class evidence over the world's `classes` (perception.md, "Class evidence fused
/// over looks"): for each class the classifier knows (`classMap`: its class i is the world's
/// classMap[i], -1 for none) the natural log of its probability with a hundredth of doubt
/// spread evenly over the model's classes; a world's class the model does not know gets the
/// log of that share alone. Empty when the prediction has no probabilities for the model's
/// classes, or when its best class is one the world does not have (such a look says nothing
/// of which of the world's classes is there).
std::vector<double> lookEvidence(const Prediction& prediction, const std::vector<int>& classMap,
                                 std::size_t classes);

/// Adds the evidence of `prior` (the percept the look's place matches, when it has evidence
/// for as many classes) to the look's percept's, makes it relative to its best class and
/// floors it 9 nats below, and sets the class (the best, or -1 when its share is below
/// `minimum`) and the confidence (the best's share, a softmax) from it. A look with no
/// evidence takes the prior's, and so its class; with neither nothing changes.
void fuseEvidence(Percept& p, const Percept* prior, double minimum);

/// Everything a tick's look tells the memory `out`: each region of the overview is taken in
/// by the percept it matches best (the others it is near are kept alive); `seen`, the look's
/// new percept, placed by the attended region (`look.focus`) or by the foveal views
/// (`fovealPlace`), takes in `out[prior]` (the percept its place matched when the look was
/// made, whose evidence it has; -1 for none) and replaces those of its place (the attended
/// region is then left to it); percepts of one place are merged; every percept's error is its
/// covariance's largest deviation; distances are from `eye`, and the memory is sorted by them.
void remember(const Look& look, const std::optional<Percept>& seen, int prior, bool fovealPlace,
              const Vec3& eye, double focal, bool strip, double now, std::vector<Percept>& out);

}  // namespace somod::runtime::memory
