// Compiling the world a WorldDocument holds, as it is now: the runtime reads mission files,
// so the document's mission texts (edited or not) are written to a private temporary folder
// and the agents pointed at them; diagnostics name the real mission files again.
#pragma once

#include <QStringList>

#include <memory>

#include "document/world_document.h"
#include "somod/formats/diagnostics.h"
#include "somod/runtime/model.h"

namespace somod::modeler {

/// The compiled world of document (null, with the reasons, when it does not compile).
std::shared_ptr<const runtime::Model> compileDocumentWorld(const WorldDocument& document,
                                                           formats::Diagnostics& diagnostics);

/// The class names the world's objects declare, as a compiled model lists them.
QStringList worldClasses(const runtime::Model& model);

}  // namespace somod::modeler
