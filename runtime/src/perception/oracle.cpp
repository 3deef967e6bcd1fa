// The oracle perceiver and the eyes' geometry.
#include <cmath>

#include "../state/internal.h"
#include "somod/runtime/perceiver.h"

namespace somod::runtime {

Perceiver::~Perceiver() = default;

EyePoses eyePoses(const Model& model, const State& state, int agent) {
  const AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  const formats::HeadSpec& h = model.agents[static_cast<std::size_t>(agent)].body.spec.head;
  EyePoses e;
  e.head = detail::bodyPose(a);
  e.head.translate(Vec3(h.forward, 0.0, h.height));
  e.head.rotate(Eigen::AngleAxisd(a.pan, Vec3::UnitZ()));
  e.head.rotate(Eigen::AngleAxisd(-a.tilt, Vec3::UnitY()));
  e.center = e.head.translation();
  e.gaze = e.head.linear() * Vec3::UnitX();
  e.left = e.head * Vec3(0.0, 0.5 * h.baseline, 0.0);
  e.right = e.head * Vec3(0.0, -0.5 * h.baseline, 0.0);
  e.leftDir =
      e.head.linear() * (Eigen::AngleAxisd(-0.5 * a.vergence, Vec3::UnitZ()) * Vec3::UnitX());
  e.rightDir =
      e.head.linear() * (Eigen::AngleAxisd(0.5 * a.vergence, Vec3::UnitZ()) * Vec3::UnitX());
  return e;
}

void OraclePerceiver::perceive(const Model& model, const State& state, int agent, Rng& rng,
                               std::vector<Percept>& out) {
  (void)rng;
  out.clear();
  const AgentState& a = state.agents[static_cast<std::size_t>(agent)];
  const formats::PerceptionSettings& settings =
      model.agents[static_cast<std::size_t>(agent)].perception;
  const EyePoses eyes = eyePoses(model, state, agent);
  const double gazeYaw = std::atan2(eyes.gaze.y(), eyes.gaze.x());
  for (const auto& [instance, distance] : a.near) {
    (void)distance;
    const ObjectModel& om = model.objects[static_cast<std::size_t>(
        model.instances[static_cast<std::size_t>(instance)].object)];
    if (!om.perceptible) continue;
    const Vec3 center = state.instances[static_cast<std::size_t>(instance)].bounds.center();
    const Vec3 d = center - eyes.center;
    const double range = d.norm();
    if (range > settings.range) continue;
    if (std::abs(detail::angleDiff(std::atan2(d.y(), d.x()), gazeYaw)) > 0.5 * settings.fieldOfView)
      continue;
    Percept p;
    p.classIndex = om.classIndex;
    p.instance = instance;
    p.position = center;
    p.distance = range;
    out.push_back(p);
  }
}

}  // namespace somod::runtime
