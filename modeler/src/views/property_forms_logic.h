// Property forms of the classes with nested structure: commands (parameters and moves),
// variables (type, domain, initial value) and behaviours (header fields).
#pragma once

#include "views/property_form.h"

namespace somod::modeler {

/// Name, description, parameters table and moves table of a command.
void buildCommandForm(PropertyForm& form);
/// Name, type, initial value and domain of a variable.
void buildVariableForm(PropertyForm& form);
/// Name, description, capacity and precondition of a behaviour (its instructions are
/// edited in the behaviour editor).
void buildBehaviourForm(PropertyForm& form);

/// Parses a value for a variable of the given type; nullopt (and why) when it does not fit.
std::optional<formats::Value> parseVariableValue(const formats::Variable& variable,
                                                 const std::string& text, QString* problem);

}  // namespace somod::modeler
