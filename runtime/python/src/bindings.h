// The parts of the _somod extension module, each registered by its own file.
#pragma once

#include <pybind11/pybind11.h>

namespace somod::python {

/// Objects, worlds, behaviours: bind_formats.cpp.
void bindFormats(pybind11::module_& m);
/// Compiled worlds and runs: bind_runtime.cpp.
void bindRuntime(pybind11::module_& m);
/// The perception service client: bind_service.cpp.
void bindService(pybind11::module_& m);

}  // namespace somod::python
