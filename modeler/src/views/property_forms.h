// The property form of each kind of item.
#pragma once

#include "somod/formats/postures.h"
#include "views/property_form.h"

namespace somod::modeler {

/// Fills form with the fields of its item; postures (may be null) lists named postures.
void buildForm(PropertyForm& form, const formats::PostureLibrary* postures);

/// A text that changes when the form's layout (not just its values) must change, e.g. a
/// part switching from a box to a mesh.
std::string formShape(const formats::SmartObject& object, ItemRef ref);

}  // namespace somod::modeler
