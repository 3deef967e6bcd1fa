// One client connection: newline-delimited frames in, answers out in order, limits and
// timeouts enforced on the network thread; requests answered on the pool (session.cpp).
#include "connection.h"

#include <algorithm>
#include <cstdio>

namespace somod::runtime::service::detail {

namespace {

using Seconds = std::chrono::duration<double>;

Clock::duration span(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(Seconds(seconds));
}

/// The seq of a small frame, for errors answered without running it.
Json seqOf(const std::string& frame) {
  if (frame.size() > 4096) return nullptr;
  const Json j = Json::parse(frame, nullptr, false);
  if (j.is_object() && j.contains("seq") && (j["seq"].is_number() || j["seq"].is_string()))
    return j["seq"];
  return nullptr;
}

}  // namespace

Connection::Connection(asio::ip::tcp::socket socket, ServerShared& shared, int id)
    : socket_(std::move(socket)),
      shared_(shared),
      id_(id),
      work_(asio::make_strand(shared.pool.get_executor())),
      timer_(shared.io),
      lastActivity_(Clock::now()),
      opened_(lastActivity_),
      session_(shared.context) {
  asio::error_code ec;
  const auto remote = socket_.remote_endpoint(ec);
  peer_ =
      ec ? std::string("?") : remote.address().to_string() + ":" + std::to_string(remote.port());
}

std::string Connection::who() const {
  return "connection " + std::to_string(id_) + " (" + peer_ + ")";
}

void Connection::start() {
  asio::error_code ec;
  socket_.set_option(asio::ip::tcp::no_delay(true), ec);  // one small answer per query
  shared_.log(ServerOptions::Log::Verbose, who() + " opened");
  read();
  arm();
}

void Connection::reject(const std::string& code, const std::string& message) {
  shared_.log(ServerOptions::Log::Normal, who() + " refused: " + message);
  reading_ = false;
  lastActivity_ = Clock::now();
  closeReason_ = "refused";
  send(errorJson(code, message, true));
  closeAfterWrites();
  arm();
}

void Connection::read() {
  if (!reading_ || closed_) return;
  socket_.async_read_some(asio::buffer(buffer_),
                          [self = shared_from_this()](const asio::error_code& ec, std::size_t n) {
                            self->onRead(ec, n);
                          });
}

void Connection::onRead(const asio::error_code& ec, std::size_t n) {
  if (closed_) return;
  if (ec) {
    reading_ = false;
    if (ec == asio::error::operation_aborted) return;
    // The peer ended: answer what it already asked, then close.
    closeReason_ = ec == asio::error::eof ? "client closed" : "read failed: " + ec.message();
    closeAfterWrites();
    return;
  }
  const Clock::time_point now = Clock::now();
  if (!since_) since_ = now;
  // Only the bytes just read can hold the first newline: a long frame arriving in 16 KB
  // reads is scanned once, not once per read (quadratic, and on the one network thread).
  const std::size_t fresh = partial_.size();
  partial_.append(buffer_.data(), n);
  std::size_t start = 0;
  bool oversize = false;
  for (std::size_t end; (end = partial_.find('\n', std::max(start, fresh))) != std::string::npos;
       start = end + 1) {
    std::size_t length = end - start;
    if (length > 0 && partial_[end - 1] == '\r') --length;
    if (length > shared_.options.maxFrame) {
      oversize = true;
      break;
    }
    since_ = now;  // the next frame starts here
    if (length > 0) {
      lastActivity_ = now;
      dispatch(partial_.substr(start, length));
    }
    if (!reading_) return;
  }
  partial_.erase(0, start);
  if (partial_.empty()) since_.reset();
  if (oversize || partial_.size() > shared_.options.maxFrame + 1) {  // + 1: a '\r' may end it
    fatal("frame-too-large", "a frame is longer than the limit of " +
                                 std::to_string(shared_.options.maxFrame) + " bytes");
    return;
  }
  read();
}

void Connection::dispatch(std::string frame) {
  ++requests_;
  if (stopping_) {
    send(errorJson("shutting-down", "the server is stopping", false, seqOf(frame)));
    return;
  }
  if (inFlight_ >= shared_.options.maxQueued) {
    shared_.log(ServerOptions::Log::Normal, who() + " error busy: request dropped");
    send(errorJson("busy",
                   "more than " + std::to_string(shared_.options.maxQueued) +
                       " requests waiting on this connection; this one was dropped",
                   false, seqOf(frame)));
    return;
  }
  ++inFlight_;
  asio::post(work_, [self = shared_from_this(), frame = std::move(frame)] {
    // Nobody is left to answer (the write of an earlier answer failed): skip the work.
    Reply reply =
        self->closed_.load(std::memory_order_relaxed) ? Reply{} : self->session_.handle(frame);
    asio::post(self->shared_.io, [self, reply = std::move(reply)] { self->finished(reply); });
  });
}

void Connection::finished(const Reply& reply) {
  --inFlight_;
  lastActivity_ = Clock::now();
  if (closed_) return;
  shared_.log(ServerOptions::Log::Verbose, who() + " " + reply.type);
  if (!reply.error.empty())
    shared_.log(ServerOptions::Log::Normal, who() + " error " + reply.error);
  for (const Json& frame : reply.frames) send(frame);
  if (reply.close) {
    closeReason_ = reply.type == "goodbye" ? "goodbye" : reply.error;
    reading_ = false;
    closeAfterWrites();
  } else if (stopping_ && inFlight_ == 0) {
    stop();
  } else if (!reading_ && inFlight_ == 0) {
    closeAfterWrites();
  }
}

void Connection::send(const Json& frame) {
  if (closed_) return;
  if (out_.size() >= static_cast<std::size_t>(shared_.options.maxPendingAnswers)) {
    close("not reading its answers");
    return;
  }
  std::string text = frame.dump(-1, ' ', false, Json::error_handler_t::replace);
  text += '\n';
  out_.push_back(std::move(text));
  writeNext();
}

void Connection::writeNext() {
  if (writing_ || closed_) return;
  if (out_.empty()) {
    if (closeWhenSent_ && inFlight_ == 0) close(closeReason_);
    return;
  }
  writing_ = true;
  asio::async_write(socket_, asio::buffer(out_.front()),
                    [self = shared_from_this()](const asio::error_code& ec, std::size_t) {
                      self->writing_ = false;
                      if (self->closed_) return;
                      if (ec) {
                        self->close("write failed: " + ec.message());
                        return;
                      }
                      self->out_.pop_front();
                      self->writeNext();
                    });
}

void Connection::closeAfterWrites() {
  closeWhenSent_ = true;
  writeNext();
}

void Connection::stop() {
  if (closed_) return;
  stopping_ = true;
  if (inFlight_ > 0) return;  // finished() calls again
  reading_ = false;
  closeReason_ = "server stopping";
  send({{"type", "goodbye"}, {"reason", "shutting-down"}});
  closeAfterWrites();
}

void Connection::fatal(const std::string& code, const std::string& message) {
  shared_.log(ServerOptions::Log::Normal, who() + " error " + code + ": " + message);
  reading_ = false;
  lastActivity_ = Clock::now();  // the error frame gets a read timeout to leave
  closeReason_ = code;
  send(errorJson(code, message, true));
  closeAfterWrites();
}

void Connection::arm() {
  if (closed_) return;
  const ServerOptions& o = shared_.options;
  const double period = std::clamp(0.25 * std::min(o.idleTimeout, o.readTimeout), 0.01, 1.0);
  timer_.expires_after(span(period));
  timer_.async_wait([self = shared_from_this()](const asio::error_code& ec) {
    if (!ec) self->onTimer();
  });
}

void Connection::onTimer() {
  if (closed_) return;
  const Clock::time_point now = Clock::now();
  const ServerOptions& o = shared_.options;
  if (closeWhenSent_ && now - lastActivity_ > span(o.readTimeout) && inFlight_ == 0) {
    close(closeReason_ + " (answers not taken)");  // a peer that never reads them
    return;
  }
  if (reading_ && since_ && !partial_.empty() && now - *since_ > span(o.readTimeout)) {
    fatal("timeout",
          "a frame was begun but not ended within " + std::to_string(o.readTimeout) + " s");
  } else if (reading_ && partial_.empty() && inFlight_ == 0 && out_.empty() &&
             now - lastActivity_ > span(o.idleTimeout)) {
    fatal("timeout", "no request for " + std::to_string(o.idleTimeout) + " s");
  }
  arm();
}

void Connection::abort(const std::string& why) {
  close(why);
}

void Connection::close(const std::string& why) {
  if (closed_) return;
  closed_ = true;
  reading_ = false;
  out_.clear();
  timer_.cancel();
  asio::error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  socket_.close(ec);
  char summary[96];
  std::snprintf(summary, sizeof summary, ": %ld request(s) in %.2f s, closed: ", requests_,
                std::chrono::duration<double>(Clock::now() - opened_).count());
  shared_.log(ServerOptions::Log::Normal, who() + summary + why);
  shared_.closed(id_);
}

}  // namespace somod::runtime::service::detail
