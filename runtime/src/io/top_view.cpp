// Top-view pictures of a run, after the paper's Figure 3: objects seen from above, agents
// with their eyes' view cones and arms, and what each agent perceives.
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <sstream>

#include "../agent/agent.h"
#include "../state/internal.h"
#include "png.h"
#include "somod/runtime/output.h"
#include "somod/runtime/perceiver.h"

namespace somod::runtime {

namespace {

struct Canvas {
  cv::Mat image;
  double scale = 100;  // pixels per metre
  double x0 = 0, y1 = 0;
  cv::Point at(const Vec3& p) const {
    return {static_cast<int>(std::lround((p.x() - x0) * scale)),
            static_cast<int>(std::lround((y1 - p.y()) * scale))};
  }
};

cv::Scalar bgr(const Vec3& rgb, double shade = 1.0) {
  return cv::Scalar(255 * std::clamp(rgb.z() * shade, 0.0, 1.0),
                    255 * std::clamp(rgb.y() * shade, 0.0, 1.0),
                    255 * std::clamp(rgb.x() * shade, 0.0, 1.0));
}

void drawPart(Canvas& c, const PartModel& part, const Iso3& world) {
  if (!part.mesh || part.mesh->vertices.empty()) return;
  std::vector<cv::Point> points;
  points.reserve(part.mesh->vertices.size());
  for (const Eigen::Vector3f& v : part.mesh->vertices)
    points.push_back(c.at(world * v.cast<double>()));
  std::vector<cv::Point> hull;
  cv::convexHull(points, hull);
  cv::fillConvexPoly(c.image, hull, bgr(part.material.color), cv::LINE_AA);
  cv::polylines(c.image, hull, true, bgr(part.material.color, 0.55), 1, cv::LINE_AA);
}

void arrow(Canvas& c, const Vec3& from, const Vec3& dir, double length, const cv::Scalar& colour) {
  cv::arrowedLine(c.image, c.at(from), c.at(from + length * dir), colour, 1, cv::LINE_AA, 0, 0.3);
}

void drawAgent(Canvas& c, const Model& model, const State& state, int i) {
  const AgentModel& am = model.agents[static_cast<std::size_t>(i)];
  const AgentState& a = state.agents[static_cast<std::size_t>(i)];
  const double r = am.body.spec.radius;
  const Vec3 centre(a.x, a.y, 0);
  const cv::Scalar body(210, 160, 90), dark(120, 70, 20), cone(60, 60, 200);
  cv::circle(c.image, c.at(centre), static_cast<int>(r * c.scale), body, cv::FILLED, cv::LINE_AA);
  cv::circle(c.image, c.at(centre), static_cast<int>(r * c.scale), dark, 1, cv::LINE_AA);
  cv::line(c.image, c.at(centre), c.at(centre + r * Vec3(std::cos(a.yaw), std::sin(a.yaw), 0)),
           dark, 2, cv::LINE_AA);
  // The attention window: each eye's field of view, as the two conic regions of Figure 3.
  const EyePoses eyes = eyePoses(model, state, i);
  const double half = 0.5 * am.perception.fieldOfView;
  const double reach = std::min(am.perception.range, 2.5);
  for (const auto& [eye, dir] :
       {std::pair{eyes.left, eyes.leftDir}, std::pair{eyes.right, eyes.rightDir}}) {
    const double yaw = std::atan2(dir.y(), dir.x());
    const Vec3 flat(eye.x(), eye.y(), 0);
    for (double side : {-half, half})
      cv::line(c.image, c.at(flat),
               c.at(flat + reach * Vec3(std::cos(yaw + side), std::sin(yaw + side), 0)), cone, 1,
               cv::LINE_AA);
    cv::circle(c.image, c.at(flat), 2, cone, cv::FILLED, cv::LINE_AA);
  }
  for (std::size_t k = 0; k < a.arms.size(); ++k) {
    const std::vector<Vec3> points =
        detail::armPoints(am.body.arms[k], detail::bodyPose(a), a.arms[k].joints);
    std::vector<cv::Point> line;
    for (const Vec3& p : points) line.push_back(c.at(p));
    cv::polylines(c.image, line, false, cv::Scalar(30, 30, 30), 2, cv::LINE_AA);
    cv::circle(
        c.image, line.back(), 3,
        a.arms[k].mode == ArmState::Mode::Holding ? cv::Scalar(0, 160, 0) : cv::Scalar(30, 30, 30),
        cv::FILLED, cv::LINE_AA);
  }
  for (const Percept& p : a.percepts)
    cv::circle(c.image, c.at(p.position), 6,
               p.whole ? cv::Scalar(0, 0, 220) : cv::Scalar(0, 140, 255), 1, cv::LINE_AA);
  cv::putText(c.image, am.name, c.at(centre + Vec3(r, r, 0)), cv::FONT_HERSHEY_SIMPLEX, 0.4, dark,
              1, cv::LINE_AA);
}

}  // namespace

formats::Diagnostics writeTopView(const Model& model, const State& state, const std::string& path,
                                  const TopViewOptions& options) {
  Aabb world = model.bounds;
  for (const InstanceState& is : state.instances) world.add(is.bounds);
  for (const AgentState& a : state.agents) world.add(Vec3(a.x, a.y, 0));
  if (world.empty()) world.add(Vec3::Zero());
  const double w = world.size().x() + 2 * options.margin, h = world.size().y() + 2 * options.margin;
  Canvas c;
  c.scale = options.width / std::max(w, 1.0);
  c.x0 = world.min.x() - options.margin;
  c.y1 = world.max.y() + options.margin;
  c.image = cv::Mat(std::max(1, static_cast<int>(std::lround(h * c.scale))), options.width, CV_8UC3,
                    cv::Scalar(250, 250, 250));
  for (int x = static_cast<int>(std::floor(c.x0)); x <= static_cast<int>(std::ceil(c.x0 + w)); ++x)
    cv::line(c.image, c.at(Vec3(x, c.y1, 0)), c.at(Vec3(x, c.y1 - h, 0)), cv::Scalar(232, 232, 232),
             1);
  for (int y = static_cast<int>(std::floor(c.y1 - h)); y <= static_cast<int>(std::ceil(c.y1)); ++y)
    cv::line(c.image, c.at(Vec3(c.x0, y, 0)), c.at(Vec3(c.x0 + w, y, 0)), cv::Scalar(232, 232, 232),
             1);
  // Lower parts first, so that what stands on a counter is drawn over it.
  struct Item {
    double z;
    std::size_t instance, part;
  };
  std::vector<Item> items;
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
    for (std::size_t p = 0; p < om.parts.size(); ++p)
      items.push_back(
          {om.parts[p].bounds.transformed(state.instances[i].partWorld[p]).max.z(), i, p});
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.z < b.z; });
  for (const Item& it : items) {
    const ObjectModel& om =
        model.objects[static_cast<std::size_t>(model.instances[it.instance].object)];
    drawPart(c, om.parts[it.part], state.instances[it.instance].partWorld[it.part]);
  }
  for (std::size_t i = 0; i < model.instances.size(); ++i) {
    const ObjectModel& om = model.objects[static_cast<std::size_t>(model.instances[i].object)];
    for (std::size_t p = 0; p < om.positions.size(); ++p) {
      const Iso3 pose =
          detail::positionPose(model, state, static_cast<int>(i), static_cast<int>(p), -1);
      const Vec3 at(pose.translation().x(), pose.translation().y(), 0);
      cv::circle(c.image, c.at(at), 4, cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
      arrow(c, at, pose.linear() * Vec3::UnitX(), 0.25, cv::Scalar(150, 150, 150));
    }
    const Aabb& b = state.instances[i].bounds;
    cv::putText(c.image, model.instances[i].name,
                c.at(Vec3(b.min.x(), b.min.y(), 0)) + cv::Point(0, 12), cv::FONT_HERSHEY_SIMPLEX,
                0.35, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < state.agents.size(); ++i)
    drawAgent(c, model, state, static_cast<int>(i));
  std::ostringstream label;
  label.precision(2);
  label << std::fixed << (model.name.empty() ? std::string("world") : model.name)
        << "   t = " << state.time << " s   tick " << state.tick;
  cv::putText(c.image, label.str(), cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  return detail::writePicture(path, c.image);
}

}  // namespace somod::runtime
