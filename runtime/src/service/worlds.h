// Internal: declared worlds, compiled once and shared read-only by every session that
// declares the same world (same file and modification time, or the same definition).
#pragma once

#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "somod/runtime/classifier.h"
#include "somod/runtime/model.h"
#include "somod/runtime/perceiver.h"
#include "somod/runtime/service/protocol.h"

namespace somod::runtime::service::detail {

/// A compiled world and its agents' perceivers (thread-safe: perceive() only reads).
struct DeclaredWorld {
  std::shared_ptr<const Model> model;
  std::vector<std::shared_ptr<Perceiver>> perceivers;  ///< per agent
  std::vector<std::string> modelFiles;                 ///< per agent; empty for the oracle
  formats::Diagnostics warnings;
};

/// Compiles declared worlds, keeping the few most recent ones for the next sessions.
class WorldCache {
 public:
  /// serverModel: the classifier every retina agent uses (--model), or null for theirs.
  WorldCache(std::shared_ptr<const PerceptionModel> serverModel, std::string serverModelFile);
  /// The world of a `declare` request's "world" member, with "perceiver" overriding every
  /// agent's when not empty. Throws ServiceError (bad-message, declare-failed) with the
  /// diagnostics in *diagnostics.
  std::shared_ptr<const DeclaredWorld> declare(const Json& world, const std::string& perceiver,
                                               Json* diagnostics);

 private:
  std::shared_ptr<const DeclaredWorld> build(const std::string& file, const std::string& perceiver,
                                             Json* diagnostics);
  std::shared_ptr<const PerceptionModel> serverModel_;
  std::string serverModelFile_;
  std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<const DeclaredWorld>>> recent_;
};

/// Diagnostics as protocol JSON (file, line, column, pointer, code, message).
Json diagnosticsJson(const formats::Diagnostics& d);

}  // namespace somod::runtime::service::detail
