// The perception service client in the _somod extension: one connection, raw protocol
// frames as dicts (docs/protocol.md). somod/service.py wraps it as somod.PerceptionClient.
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "somod/runtime/service/client.h"

namespace somod::python {

namespace svc = somod::runtime::service;

namespace {

/// A failure of the connection itself, as the error frame the server would have sent.
py::object errorFrame(const svc::ServiceError& e) {
  return jsonToPy(svc::errorJson(e.code(), e.what(), true));
}

}  // namespace

void bindService(py::module_& m) {
  py::class_<svc::Client>(m, "PerceptionClient",
                          "One connection to a perception service; frames as dicts.")
      .def(py::init<>())
      .def(
          "connect",
          [](svc::Client& c, const std::string& url, const std::string& token,
             double connectTimeout, double replyTimeout) -> py::object {
            svc::ClientOptions o;
            o.token = token;
            o.connectTimeout = connectTimeout;
            o.replyTimeout = replyTimeout;
            o.name = "somod-python";
            try {
              py::gil_scoped_release release;
              c.connect(svc::Endpoint::parse(url), o);
            } catch (const svc::ServiceError& e) {
              return errorFrame(e);
            }
            return jsonToPy(c.hello());
          },
          py::arg("url"), py::arg("token") = "", py::arg("connect_timeout") = 5.0,
          py::arg("reply_timeout") = 60.0)
      .def(
          "request",
          [](svc::Client& c, py::handle frame) -> py::object {
            const formats::Json request = jsonFromPy(frame, "request");
            formats::Json answer;
            try {
              py::gil_scoped_release release;
              answer = c.request(request);
            } catch (const svc::ServiceError& e) {
              return errorFrame(e);
            }
            return jsonToPy(answer);
          },
          py::arg("frame"))
      .def("goodbye",
           [](svc::Client& c) {
             py::gil_scoped_release release;
             c.goodbye();
           })
      .def("close", &svc::Client::close)
      .def_property_readonly("connected", &svc::Client::connected);
}

}  // namespace somod::python
