// The _somod extension module: the C++ side of the somod Python package. Users import
// somod, whose modules (objects, behaviours, worlds, io, runtime, state) wrap this one.
#include "bindings.h"

PYBIND11_MODULE(_somod, m) {
  m.doc() = "The C++ side of the somod package; use the somod package itself.";
  m.attr("version") = SOMOD_VERSION;
  somod::python::bindFormats(m);
  somod::python::bindRuntime(m);
  somod::python::bindService(m);
}
