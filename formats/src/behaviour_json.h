// Internal: behaviours, instructions and conditions to and from structured JSON.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "field_reader.h"
#include "somod/formats/behaviour.h"

namespace somod::formats::detail {

/// Insertion-ordered JSON, used by writers so that key order is the canonical one.
using OJson = nlohmann::ordered_json;

/// Reads a condition; nullopt after reporting when it cannot be read.
std::optional<Condition> readCondition(const Json& json, const std::string& pointer,
                                       ReadContext& context);
/// Reads an instruction; nullopt after reporting when it cannot be read.
std::optional<Instruction> readInstruction(const Json& json, const std::string& pointer,
                                           ReadContext& context);
/// Reads a behaviour; bad instructions are reported and skipped.
std::optional<Behaviour> readBehaviour(const Json& json, const std::string& pointer,
                                       ReadContext& context);

/// Canonical JSON of a condition, an instruction and a behaviour.
OJson conditionJson(const Condition& condition);
OJson instructionJson(const Instruction& instruction);
OJson behaviourJson(const Behaviour& behaviour);

/// Appends unknown members (sorted, as nlohmann::json keeps them) after the known ones.
void appendExtra(OJson& out, const Json& extra);

}  // namespace somod::formats::detail
