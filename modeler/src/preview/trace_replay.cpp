#include "preview/trace_replay.h"

#include <QFile>

#include <algorithm>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "somod/formats/behaviour.h"

namespace somod::modeler {

namespace {

using Json = nlohmann::json;

/// A problem with one line of the trace; caught per line and turned into a diagnostic.
struct TraceError : std::runtime_error {
  explicit TraceError(const std::string& message, int at = 1)
      : std::runtime_error(message), column(at) {}
  int column;
};

double number(const Json& j, const char* what) {
  if (!j.is_number()) throw TraceError(std::string(what) + " is not a number");
  return j.get<double>();
}

Eigen::Vector3d vec3(const Json& j, const char* what) {
  if (!j.is_array() || j.size() != 3) throw TraceError(std::string(what) + " is not [x, y, z]");
  return {number(j[0], what), number(j[1], what), number(j[2], what)};
}

runtime::Iso3 pose7(const Json& j) {
  if (!j.is_array() || j.size() != 7)
    throw TraceError("a part pose is not [x, y, z, qw, qx, qy, qz]");
  runtime::Iso3 t = runtime::Iso3::Identity();
  t.translation() = Eigen::Vector3d(number(j[0], "x"), number(j[1], "y"), number(j[2], "z"));
  t.linear() = Eigen::Quaterniond(number(j[3], "qw"), number(j[4], "qx"), number(j[5], "qy"),
                                  number(j[6], "qz"))
                   .normalized()
                   .toRotationMatrix();
  return t;
}

template <class T, class N>
int indexNamed(const std::vector<T>& list, const std::string& name, N nameOf) {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (nameOf(list[i]) == name) return int(i);
  return -1;
}

void applyArm(const Json& j, runtime::ArmState& arm) {
  if (j.contains("joints")) {
    const Json& q = j["joints"];
    if (!q.is_array() || q.size() != arm.joints.size())
      throw TraceError("an arm's joints do not match the agent's body");
    for (std::size_t i = 0; i < q.size(); ++i) arm.joints[i] = number(q[i], "a joint angle");
  }
  if (j.contains("fingers") && j["fingers"].is_array())
    for (std::size_t i = 0; i < j["fingers"].size() && i < arm.fingers.size(); ++i)
      arm.fingers[i] = number(j["fingers"][i], "a finger angle");
  static const char* const kModes[] = {"idle", "resting", "reaching", "holding"};
  const std::string mode = j.value("mode", "idle");
  for (int m = 0; m < 4; ++m)
    if (mode == kModes[m]) arm.mode = runtime::ArmState::Mode(m);
}

void applyAgent(const runtime::Model& model, const Json& j, runtime::State& state) {
  const int agent = model.findAgent(j.value("agent", ""));
  if (agent < 0) throw TraceError("the world has no agent '" + j.value("agent", "") + "'");
  const runtime::AgentModel& am = model.agents[std::size_t(agent)];
  runtime::AgentState& a = state.agents[std::size_t(agent)];
  const Eigen::Vector3d p = vec3(j.at("pose"), "pose");
  a.x = p.x();
  a.y = p.y();
  a.yaw = p.z();
  a.z = j.contains("z") ? number(j["z"], "z") : 0.0;
  const Eigen::Vector3d head = vec3(j.at("head"), "head");
  a.pan = head.x();
  a.tilt = head.y();
  a.vergence = head.z();
  if (j.contains("arms") && j["arms"].is_object()) {
    for (std::size_t k = 0; k < am.body.arms.size() && k < a.arms.size(); ++k) {
      const char* side = formats::handName(am.body.arms[k].side);
      if (j["arms"].contains(side)) applyArm(j["arms"][side], a.arms[k]);
    }
  }
  a.walk.active = j.value("walking", false);
  static const char* const kStatus[] = {"idle", "running", "completed", "failed"};
  const std::string status = j.value("mission", "idle");
  for (int s = 0; s < 4; ++s)
    if (status == kStatus[s]) a.mission.status = runtime::MissionState::Status(s);
  if (j.contains("task")) {
    const std::string task = j.value("task", "");
    a.mission.task = indexNamed(am.tasks, task, [](const runtime::TaskModel& t) { return t.name; });
    a.mission.step = j.value("step", 0);
  } else {
    a.mission.task = int(am.tasks.size());
  }
  a.run = runtime::RunState{};
  if (j.contains("behaviour") && j["behaviour"].is_object()) {
    const Json& b = j["behaviour"];
    const int instance = model.findInstance(b.value("object", ""));
    if (instance < 0) throw TraceError("the world has no object '" + b.value("object", "") + "'");
    const runtime::ObjectModel& om =
        model.objects[std::size_t(model.instances[std::size_t(instance)].object)];
    const int behaviour = om.findBehaviour(b.value("behaviour", ""));
    if (behaviour >= 0) {
      a.run.active = true;
      a.run.instance = instance;
      a.run.behaviour = behaviour;
      a.run.stack = {{behaviour, b.value("instruction", 0)}};
    }
  }
  a.percepts.clear();
  for (const Json& x : j.value("perceived", Json::array())) {
    runtime::Percept percept;
    percept.classIndex = model.classIndex(x.value("class", ""));
    const Json instance = x.value("instance", Json());
    percept.instance = instance.is_string() ? model.findInstance(instance.get<std::string>()) : -1;
    percept.whole = x.value("whole", true);
    percept.position = vec3(x.at("position"), "a percept's position");
    percept.confidence = x.value("confidence", 1.0);
    // Traces of before the fused memory have neither (docs/trace.md).
    percept.error = x.value("error", 0.0);
    percept.distance = x.value("distance", 0.0);
    a.percepts.push_back(percept);
  }
  a.contact = j.value("contact", false);
  a.heldMass = j.value("held_mass", 0.0);
  if (j.contains("odometry")) a.odometry = vec3(j["odometry"], "odometry");
}

void applyObject(const runtime::Model& model, const Json& j, runtime::State& state) {
  const int instance = model.findInstance(j.value("object", ""));
  if (instance < 0) throw TraceError("the world has no object '" + j.value("object", "") + "'");
  const runtime::ObjectModel& om =
      model.objects[std::size_t(model.instances[std::size_t(instance)].object)];
  runtime::InstanceState& is = state.instances[std::size_t(instance)];
  const Json variables = j.value("variables", Json::object());
  for (const auto& [name, value] : variables.items()) {
    const int v = indexNamed(om.variables, name, [](const formats::Variable& x) { return x.name; });
    std::optional<formats::Value> parsed = formats::valueFromJson(value);
    if (v >= 0 && parsed) is.variables[std::size_t(v)] = *parsed;
  }
  const Json actions = j.value("actions", Json::object());
  for (const auto& [name, value] : actions.items()) {
    const int k =
        indexNamed(om.actions, name, [](const runtime::ActionModel& x) { return x.name; });
    if (k >= 0) is.actions[std::size_t(k)] = number(value, "an action value");
  }
  const Json parts = j.value("parts", Json::object());
  for (const auto& [name, value] : parts.items()) {
    const int k = om.findPart(name);
    if (k < 0)
      throw TraceError("object '" + j.value("object", "") + "' has no part '" + name + "'");
    is.partWorld[std::size_t(k)] = pose7(value);
  }
}

void applyInteraction(const runtime::Model& model, const Json& j, runtime::State& state) {
  const int instance = model.findInstance(j.value("interaction", ""));
  if (instance < 0)
    throw TraceError("the world has no object '" + j.value("interaction", "") + "'");
  const runtime::ObjectModel& om =
      model.objects[std::size_t(model.instances[std::size_t(instance)].object)];
  runtime::HistoryEntry h;
  h.agent = model.findAgent(j.value("agent", ""));
  h.behaviour = om.findBehaviour(j.value("behaviour", ""));
  h.startTick = j.value("start_tick", std::int64_t{0});
  h.endTick = j.value("end_tick", std::int64_t{0});
  h.outcome = j.value("outcome", "");
  h.reason = j.value("reason", "");
  state.instances[std::size_t(instance)].history.push_back(h);
}

}  // namespace

std::unique_ptr<TraceReplay> TraceReplay::load(const QString& path,
                                               std::shared_ptr<const runtime::Model> model,
                                               formats::Diagnostics& diagnostics) {
  auto fail = [&](int line, int column, const std::string& message) {
    formats::Diagnostic d;
    d.code = "bad-trace";
    d.file = path.toStdString();
    d.line = line;
    d.column = column;
    d.message = message;
    diagnostics.add(d);
    return nullptr;
  };
  if (!model) return fail(0, 0, "the world does not compile: no trace can be replayed on it");
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return fail(0, 0, "cannot read the trace: " + file.errorString().toStdString());
  auto replay = std::unique_ptr<TraceReplay>(new TraceReplay);
  replay->path_ = path;
  runtime::State state = runtime::makeState(*model);
  std::int64_t tick = -1;
  int lineNumber = 0;
  auto flush = [&] {
    auto frame = std::make_shared<RunFrame>();
    frame->model = model;
    frame->state = state;
    replay->frames_.push_back(std::move(frame));
  };
  while (!file.atEnd()) {
    const QByteArray bytes = file.readLine();
    ++lineNumber;
    if (bytes.trimmed().isEmpty()) continue;
    try {
      const Json j = Json::parse(bytes.constData(), bytes.constData() + bytes.size());
      if (!j.is_object() || !j.contains("tick") || !j["tick"].is_number_integer())
        throw TraceError("not a trace record (no integer \"tick\")");
      const std::int64_t t = j["tick"].get<std::int64_t>();
      if (t < tick)
        throw TraceError("tick " + std::to_string(t) + " comes after tick " + std::to_string(tick));
      if (t != tick) {
        if (tick >= 0) flush();
        tick = t;
        state.tick = t;
        state.time = j.value("time", t * model->timeStep);
      }
      if (j.contains("agent") && j.contains("pose"))
        applyAgent(*model, j, state);
      else if (j.contains("object"))
        applyObject(*model, j, state);
      else if (j.contains("interaction"))
        applyInteraction(*model, j, state);
      else
        throw TraceError("neither an agent, an object nor an interaction record");
    } catch (const Json::parse_error& e) {
      // nlohmann says "[json.exception.parse_error.101] parse error at line 1, column 2: why".
      const std::string what = e.what();
      const std::size_t why = what.find(": ");
      return fail(lineNumber, int(e.byte),
                  "not JSON: " + (why == std::string::npos ? what : what.substr(why + 2)));
    } catch (const TraceError& e) {
      return fail(lineNumber, e.column, e.what());
    } catch (const Json::out_of_range& e) {
      if (e.id != 406) return fail(lineNumber, 1, std::string("a record is damaged: ") + e.what());
      return fail(lineNumber, 1, std::string("not JSON: a number too large: ") + e.what());
    } catch (const Json::exception& e) {
      return fail(lineNumber, 1, std::string("a record member has the wrong type: ") + e.what());
    }
  }
  if (tick < 0) return fail(0, 0, "the trace has no records");
  flush();
  return replay;
}

std::shared_ptr<const RunFrame> TraceReplay::frame(int index) const {
  if (frames_.empty()) return nullptr;
  return frames_[std::size_t(std::clamp(index, 0, frameCount() - 1))];
}

int TraceReplay::indexOfTick(std::int64_t tick) const {
  const auto it = std::upper_bound(
      frames_.begin(), frames_.end(), tick,
      [](std::int64_t t, const std::shared_ptr<const RunFrame>& f) { return t < f->state.tick; });
  return std::max(0, int(it - frames_.begin()) - 1);
}

}  // namespace somod::modeler
