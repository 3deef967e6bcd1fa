// The blocking client: asynchronous Asio operations run with a deadline, so no call can hang
// on a silent server; a broken connection is reported as connection-lost.
#include "somod/runtime/service/client.h"

#include <asio.hpp>
#include <chrono>

namespace somod::runtime::service {

Endpoint Endpoint::parse(const std::string& url) {
  std::string rest = url;
  const std::string scheme = "tcp://";
  if (rest.compare(0, scheme.size(), scheme) == 0)
    rest = rest.substr(scheme.size());
  else if (rest.find("://") != std::string::npos)
    throw ServiceError("bad-url", "'" + url + "': only tcp://HOST:PORT is supported");
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size())
    throw ServiceError("bad-url", "'" + url + "' must be tcp://HOST:PORT");
  Endpoint e;
  e.host = rest.substr(0, colon);
  if (e.host.size() > 2 && e.host.front() == '[' && e.host.back() == ']')
    e.host = e.host.substr(1, e.host.size() - 2);
  const std::string port = rest.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 ||
      std::stoi(port) < 1 || std::stoi(port) > 65535)
    throw ServiceError("bad-url", "'" + url + "': the port must be a number from 1 to 65535");
  e.port = static_cast<unsigned short>(std::stoi(port));
  return e;
}

struct Client::Impl {
  asio::io_context io;
  asio::ip::tcp::socket socket{io};
  std::string in;  ///< bytes read past the last answer
  std::string where;
  ClientOptions options;
  bool open = false;

  /// Runs the io context until `done` or the deadline; on the deadline the socket closes.
  void runUntil(const bool& done, double seconds, const char* what) {
    io.restart();
    io.run_for(std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(seconds)));
    if (!done) {
      asio::error_code ec;
      socket.close(ec);
      io.restart();
      io.run();  // the cancelled operations end
      open = false;
      throw ServiceError("timeout", std::string("no ") + what + " from the perception service at " +
                                        where + " within " + std::to_string(seconds) + " s");
    }
  }

  void lost(const asio::error_code& ec) {
    asio::error_code ignored;
    socket.close(ignored);
    open = false;
    throw ServiceError("connection-lost", "lost the connection to the perception service at " +
                                              where + ": " + ec.message());
  }

  void write(const std::string& text) {
    bool done = false;
    asio::error_code result;
    asio::async_write(socket, asio::buffer(text), [&](const asio::error_code& ec, std::size_t) {
      result = ec;
      done = true;
    });
    runUntil(done, options.replyTimeout, "room to send");
    if (result) lost(result);
  }

  std::string readLine() {
    for (;;) {
      const std::size_t nl = in.find('\n');
      if (nl != std::string::npos) {
        std::string line = in.substr(0, nl);
        in.erase(0, nl + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        return line;
      }
      if (in.size() > kMaxAnswerFrame) {
        asio::error_code ignored;
        socket.close(ignored);
        open = false;
        throw ServiceError("frame-too-large", "an answer from " + where + " exceeds 16 MiB");
      }
      char buffer[65536];
      bool done = false;
      asio::error_code result;
      std::size_t got = 0;
      socket.async_read_some(asio::buffer(buffer), [&](const asio::error_code& ec, std::size_t n) {
        result = ec;
        got = n;
        done = true;
      });
      runUntil(done, options.replyTimeout, "answer");
      if (result) lost(result);
      in.append(buffer, got);
    }
  }
};

Client::Client() : impl_(std::make_unique<Impl>()) {}

Client::~Client() {
  close();
}

void Client::connect(const Endpoint& where, const ClientOptions& options) {
  Impl& s = *impl_;
  close();
  s.options = options;
  s.where = where.str();
  s.in.clear();
  asio::error_code ec;
  asio::ip::tcp::resolver resolver(s.io);
  const auto endpoints = resolver.resolve(where.host, std::to_string(where.port), ec);
  if (ec)
    throw ServiceError("connect-failed", "cannot resolve '" + where.host + "': " + ec.message());
  bool done = false;
  asio::error_code result;
  asio::async_connect(s.socket, endpoints, [&](const asio::error_code& e, const auto&) {
    result = e;
    done = true;
  });
  try {
    s.runUntil(done, options.connectTimeout, "connection");
  } catch (const ServiceError& e) {
    throw ServiceError("connect-failed", e.what());
  }
  if (result)
    throw ServiceError("connect-failed", "cannot connect to the perception service at " + s.where +
                                             ": " + result.message());
  s.socket.set_option(asio::ip::tcp::no_delay(true), ec);
  s.open = true;
  Json hello = {{"type", "hello"},
                {"versions", {kProtocolVersion}},
                {"client", options.name},
                {"capabilities", options.capabilities}};
  if (!options.token.empty()) hello["token"] = options.token;
  hello_ = call(hello);
}

bool Client::connected() const {
  return impl_->open;
}

Json Client::request(const Json& frame) {
  Impl& s = *impl_;
  if (!s.open)
    throw ServiceError("connection-lost",
                       "not connected to a perception service" +
                           (s.where.empty() ? std::string() : " (" + s.where + ")"));
  Json f = frame;
  if (!f.contains("seq")) f["seq"] = ++seq_;
  s.write(f.dump() + "\n");
  for (;;) {
    const std::string line = s.readLine();
    Json answer = Json::parse(line, nullptr, false);
    if (answer.is_discarded() || !answer.is_object())
      throw ServiceError("bad-frame",
                         "the service at " + s.where + " sent a frame that is not a JSON object");
    // Answers come in order; an error without seq (sent before reading our request, e.g.
    // a timeout) is ours too.
    if (!answer.contains("seq") || answer["seq"] == f["seq"]) {
      if (answer.value("fatal", false) ||
          (answer.value("type", "") == "goodbye" && frame.value("type", "") != "goodbye"))
        close();
      return answer;
    }
  }
}

Json Client::call(const Json& frame) {
  Json answer = request(frame);
  if (answer.value("type", "") == "error")
    throw ServiceError(answer.value("code", "error"), answer.value("message", "error"));
  if (answer.value("type", "") == "goodbye" && frame.value("type", "") != "goodbye")
    throw ServiceError("connection-lost",
                       "the perception service at " + impl_->where + " is shutting down");
  return answer;
}

Json Client::declareFile(const std::string& path, const std::string& perceiver) {
  Json request = {{"type", "declare"}, {"world", {{"file", path}}}};
  if (!perceiver.empty()) request["perceiver"] = perceiver;
  return call(request);
}

Json Client::declareDefinition(const Json& world, const Json& files, const std::string& perceiver) {
  Json request = {{"type", "declare"}, {"world", {{"definition", world}, {"files", files}}}};
  if (!perceiver.empty()) request["perceiver"] = perceiver;
  return call(request);
}

Answer Client::query(const Query& q) {
  return answerFromJson(call(queryJson(q)));
}

void Client::goodbye() {
  if (!impl_->open) return;
  try {
    request({{"type", "goodbye"}});
  } catch (const ServiceError&) {
  }
  close();
}

void Client::close() {
  Impl& s = *impl_;
  asio::error_code ec;
  s.socket.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  s.socket.close(ec);
  s.open = false;
}

}  // namespace somod::runtime::service
