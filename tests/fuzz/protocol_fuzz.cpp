// Fuzzes the perception protocol (docs/protocol.md) without sockets. The input is a session:
// newline-separated frames answered in order by one server session, as a connection would
// feed them; each frame is also decoded as the client decodes answers. Every frame must get
// a well-formed answer, bad requests a protocol error with a code, never an "internal" one
// (an exception the session did not expect), and the session must go on after errors.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "session.h"
#include "somod/runtime/service/protocol.h"

using namespace somod::runtime::service;

namespace {

detail::SessionContext& context() {
  static detail::WorldCache worlds(nullptr, "");
  static detail::SessionContext c = [] {
    detail::SessionContext s;
    s.worlds = &worlds;
    s.serverName = "somod fuzz";
    s.maxTrainViews = 8;  // training is exercised, not timed
    return s;
  }();
  return c;
}

void decodeAsClient(const std::string& frame) {
  const Json j = Json::parse(frame, nullptr, false, true);
  if (j.is_discarded() || !j.is_object()) return;
  try {
    (void)answerFromJson(j);
  } catch (const ServiceError&) {
  }
  try {
    (void)queryFromJson(j);
  } catch (const ServiceError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  detail::Session session(context());
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string frame(text.substr(start, end - start));
    start = end + 1;
    decodeAsClient(frame);
    const detail::Reply reply = session.handle(frame);
    if (reply.frames.empty()) std::abort();
    for (const Json& answer : reply.frames) {
      if (!answer.is_object() || !answer.contains("type") || !answer["type"].is_string())
        std::abort();
      if (answer["type"] == "error" && (!answer.contains("code") || answer["code"] == "internal"))
        std::abort();
      try {
        (void)answer.dump();  // answers must serialise (e.g. valid UTF-8 in messages)
      } catch (const Json::exception& e) {
        std::fprintf(stderr, "answer does not serialise (%s): %s\n", e.what(),
                     answer.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
        std::abort();
      }
    }
    if (reply.close) break;
  }
  return 0;
}
