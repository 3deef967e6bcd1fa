// Agents: bodies (arm reach) and missions (classes, behaviours and places resolved).
#include <set>

#include "compile_internal.h"
#include "somod/formats/suggest.h"

namespace somod::runtime {

BodyModel compileBody(const formats::BodySpec& spec) {
  BodyModel body;
  body.spec = spec;
  for (Hand side : {Hand::Left, Hand::Right}) {
    for (const formats::ArmSpec& a : spec.arms) {
      if (a.side != side) continue;
      ArmModel arm;
      arm.side = a.side;
      arm.shoulder = a.shoulder;
      for (const formats::JointSpec& j : a.joints) {
        JointModel jm;
        jm.name = j.name;
        jm.axis = j.axis.norm() > 1e-12 ? Vec3(j.axis.normalized()) : Vec3::UnitZ();
        jm.offset = j.offset;
        jm.min = j.min;
        jm.max = j.max;
        jm.speed = j.speed;
        arm.reach += j.offset.norm();
        arm.joints.push_back(jm);
      }
      arm.tool = a.tool;
      arm.reach += a.tool.norm();
      arm.rest = a.rest;
      arm.handSpeed = a.handSpeed;
      arm.fingerSpeed = a.fingerSpeed;
      body.arms.push_back(std::move(arm));
    }
  }
  return body;
}

namespace detail {

std::vector<TaskModel> compileMission(const formats::Mission& mission, const std::string& file,
                                      const Model& model, double defaultRange,
                                      formats::Diagnostics& diagnostics) {
  auto error = [&](const formats::Span& at, std::string message, std::string suggestion = "") {
    formats::Diagnostic d;
    d.code = "mission";
    d.file = file;
    d.line = at.line;
    d.column = at.column;
    d.message = std::move(message);
    d.suggestion = std::move(suggestion);
    diagnostics.add(std::move(d));
  };
  std::vector<TaskModel> tasks;
  std::set<std::string> taskNames;
  for (const formats::MissionTask& t : mission.tasks) {
    TaskModel task;
    task.name = t.name;
    task.priority = t.priority;
    task.repeat = t.repeat;
    task.onPreempt = t.onPreempt;
    if (!taskNames.insert(t.name).second) error(t.span, "duplicate task name '" + t.name + "'");
    int lastClass = -1;
    for (const formats::MissionStep& s : t.steps) {
      if (s.kind == formats::MissionStep::Kind::Comment) continue;
      StepModel step;
      step.kind = s.kind;
      step.timeout = s.timeout;
      if (s.timeout && !(*s.timeout > 0)) error(s.span, "a timeout must be > 0 s");
      switch (s.kind) {
        case formats::MissionStep::Kind::Find:
          step.className = s.className;
          step.classIndex = model.classIndex(s.className);
          step.tag = s.tag;
          step.within = s.within.value_or(defaultRange);
          if (step.classIndex < 0) {
            error(s.span, "no object of class '" + s.className + "' in the world",
                  formats::didYouMean(s.className, model.classes));
          }
          lastClass = step.classIndex;
          break;
        case formats::MissionStep::Kind::Use: {
          step.behaviour = s.behaviour;
          if (lastClass < 0) {
            // No find before it, or a find of an unknown class (reported there already).
            bool anyFind = false;
            for (const StepModel& earlier : task.steps)
              anyFind |= earlier.kind == formats::MissionStep::Kind::Find;
            if (!anyFind)
              error(s.span,
                    "'use " + s.behaviour + "' needs a 'find' before it in task '" + t.name + "'");
            break;
          }
          std::vector<std::string> names;
          bool found = false;
          for (const ObjectModel& o : model.objects) {
            if (o.classIndex != lastClass) continue;
            for (const BehaviourModel& b : o.behaviours) {
              names.push_back(b.name);
              found |= b.name == s.behaviour;
            }
          }
          if (!found)
            error(s.span,
                  "objects of class '" + model.classes[static_cast<std::size_t>(lastClass)] +
                      "' have no behaviour '" + s.behaviour + "'",
                  formats::didYouMean(s.behaviour, names));
          break;
        }
        case formats::MissionStep::Kind::Goto:
          if (s.point) {
            step.point = *s.point;
            step.heading = s.heading;
          } else {
            step.place = s.place;
            std::vector<std::string> names;
            bool found = false;
            for (const formats::Place& p : model.places) {
              names.push_back(p.name);
              if (p.name == s.place) {
                step.point = Vec3(p.position.x(), p.position.y(), 0.0);
                step.heading = p.heading;
                found = true;
              }
            }
            if (!found)
              error(s.span, "the world has no place '" + s.place + "'",
                    formats::didYouMean(s.place, names));
          }
          break;
        case formats::MissionStep::Kind::Wait:
          step.seconds = s.seconds;
          if (!(s.seconds >= 0)) error(s.span, "wait must be >= 0 s");
          break;
        case formats::MissionStep::Kind::Comment:
          break;
      }
      task.steps.push_back(std::move(step));
    }
    if (task.steps.empty()) error(t.span, "task '" + t.name + "' has no steps");
    tasks.push_back(std::move(task));
  }
  return tasks;
}

}  // namespace detail

int BodyModel::arm(Hand side) const {
  for (std::size_t i = 0; i < arms.size(); ++i)
    if (arms[i].side == side) return static_cast<int>(i);
  return -1;
}

}  // namespace somod::runtime
