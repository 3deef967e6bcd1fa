// The C API's getters of an object's feature classes: counts, lookups by name, items.
#include <string_view>

#include "guard.h"
#include "handles.h"

namespace somod::c {

namespace {

// The names of one feature class's items, in order; false for an unknown class.
bool featureNames(const formats::SmartObject& o, somod_feature feature,
                  std::vector<std::string_view>& out) {
  auto add = [&out](const auto& list) {
    for (const auto& item : list) out.push_back(item.name);
    return true;
  };
  switch (feature) {
    case SOMOD_FEATURE_PARTS:
      return add(o.parts);
    case SOMOD_FEATURE_ACTIONS:
      return add(o.actions);
    case SOMOD_FEATURE_COMMANDS:
      return add(o.commands);
    case SOMOD_FEATURE_POSITIONS:
      return add(o.positions);
    case SOMOD_FEATURE_GESTURES:
      return add(o.gestures);
    case SOMOD_FEATURE_VARIABLES:
      return add(o.variables);
    case SOMOD_FEATURE_BEHAVIOURS:
      return add(o.behaviours);
    case SOMOD_FEATURE_RANGE_:
      break;
  }
  return false;
}

somod_status unknownFeature(const char* function, somod_feature feature) {
  return fail(SOMOD_ERROR_INVALID_ARGUMENT, std::string(function) + ": unknown feature class " +
                                                std::to_string(static_cast<int>(feature)));
}

// The item at index of one of the object's info lists.
template <typename V>
const V* objectItem(const char* function, const somod_object* object,
                    const std::vector<V> ObjectInfos::*list, const char* what, size_t index) {
  if (object == nullptr) return missing<const V*>(function, "object");
  return itemAt(function, what, object->infos.*list, index);
}

// The item at index of a nested info list (a command's moves, a behaviour's instructions).
template <typename V>
const V* nestedItem(const char* function, const std::vector<std::vector<V>>& lists,
                    const char* outer, size_t i, const char* inner, size_t index) {
  const std::vector<V>* list = itemAt(function, outer, lists, i);
  return list == nullptr ? nullptr : itemAt(function, inner, *list, index);
}

}  // namespace

}  // namespace somod::c

using namespace somod::c;  // NOLINT: the entry points below are thin

extern "C" {

size_t somod_object_count(const somod_object* object, somod_feature feature) {
  return guardValue<size_t>(__func__, 0, [&](const char* fn) -> size_t {
    if (object == nullptr) return missing<size_t>(fn, "object");
    std::vector<std::string_view> names;
    if (!featureNames(object->object, feature, names)) return unknownFeature(fn, feature), 0;
    return names.size();
  });
}

int64_t somod_object_find(const somod_object* object, somod_feature feature, const char* name) {
  return guardValue<int64_t>(__func__, -1, [&](const char* fn) -> int64_t {
    if (object == nullptr) return failNull(fn, "object"), -1;
    if (name == nullptr) return failNull(fn, "name"), -1;
    std::vector<std::string_view> names;
    if (!featureNames(object->object, feature, names)) return unknownFeature(fn, feature), -1;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int64_t>(i);
    return -1;
  });
}

const somod_part* somod_object_part(const somod_object* object, size_t index) {
  return guardValue<const somod_part*>(__func__, nullptr, [&](const char* fn) {
    return objectItem(fn, object, &ObjectInfos::parts, "part", index);
  });
}

const somod_action* somod_object_action(const somod_object* object, size_t index) {
  return guardValue<const somod_action*>(__func__, nullptr, [&](const char* fn) {
    return objectItem(fn, object, &ObjectInfos::actions, "action", index);
  });
}

const somod_command* somod_object_command(const somod_object* object, size_t index) {
  return guardValue<const somod_command*>(__func__, nullptr, [&](const char* fn) {
    return objectItem(fn, object, &ObjectInfos::commands, "command", index);
  });
}

const somod_command_parameter* somod_object_command_parameter(const somod_object* object,
                                                              size_t command, size_t index) {
  return guardValue<const somod_command_parameter*>(__func__, nullptr, [&](const char* fn) {
    if (object == nullptr) return missing<const somod_command_parameter*>(fn, "object");
    return nestedItem(fn, object->infos.parameters, "command", command, "parameter", index);
  });
}

const somod_command_move* somod_object_command_move(const somod_object* object, size_t command,
                                                    size_t index) {
  return guardValue<const somod_command_move*>(__func__, nullptr, [&](const char* fn) {
    if (object == nullptr) return missing<const somod_command_move*>(fn, "object");
    return nestedItem(fn, object->infos.moves, "command", command, "move", index);
  });
}

const somod_position* somod_object_position(const somod_object* object, size_t index) {
  return guardValue<const somod_position*>(__func__, nullptr, [&](const char* fn) {
    return objectItem(fn, object, &ObjectInfos::positions, "position", index);
  });
}

const somod_gesture* somod_object_gesture(const somod_object* object, size_t index) {
  return guardValue<const somod_gesture*>(__func__, nullptr, [&](const char* fn) {
    return objectItem(fn, object, &ObjectInfos::gestures, "gesture", index);
  });
}

const somod_variable* somod_object_variable(const somod_object* object, size_t index) {
  return guardValue<const somod_variable*>(__func__, nullptr, [&](const char* fn) {
    return objectItem(fn, object, &ObjectInfos::variables, "variable", index);
  });
}

const somod_behaviour* somod_object_behaviour(const somod_object* object, size_t index) {
  return guardValue<const somod_behaviour*>(__func__, nullptr, [&](const char* fn) {
    return objectItem(fn, object, &ObjectInfos::behaviours, "behaviour", index);
  });
}

const somod_instruction* somod_object_instruction(const somod_object* object, size_t behaviour,
                                                  size_t index) {
  return guardValue<const somod_instruction*>(
      __func__, nullptr, [&](const char* fn) -> const somod_instruction* {
        if (object == nullptr) return missing<const somod_instruction*>(fn, "object");
        const InstructionInfos* list =
            itemAt(fn, "behaviour", object->infos.instructions, behaviour);
        return list == nullptr ? nullptr : itemAt(fn, "instruction", list->items, index);
      });
}

}  // extern "C"
