// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Internals of URDF loading: parsing with urdfdom, its log messages captured
/// for the errors, and small conversions.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "inhand/io/urdf_types.hpp"
#include "inhand/kinematics/hand_model.hpp"

namespace inhand {
namespace detail {
namespace urdf_io {

[[noreturn]] inline void fail(UrdfErrorCode code, const std::string& message) { throw UrdfError(code, message); }

inline std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

/// One message urdfdom logged while parsing.
struct LogMessage {
  std::string text;
  console_bridge::LogLevel level;
  std::string file;
  int line;
};

/// console_bridge handler that records urdfdom's messages while `sink` is set
/// and otherwise passes them on to `forward`. One static instance, so that
/// console_bridge never keeps a pointer to a destroyed handler.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename, int line) override {
    if (sink) {
      sink->push_back({text, level, filename ? filename : "", line});
    } else if (forward) {
      forward->log(text, level, filename, line);
    }
  }
  std::vector<LogMessage>* sink = nullptr;
  console_bridge::OutputHandler* forward = nullptr;
};

inline CapturingHandler& capturingHandler() {
  static CapturingHandler handler;
  return handler;
}

/// Installs the capturing handler for its lifetime (restores the previous one
/// on every path out, exceptions included).
class CaptureScope {
 public:
  explicit CaptureScope(std::vector<LogMessage>& sink) : previous_(console_bridge::getOutputHandler()) {
    CapturingHandler& h = capturingHandler();
    if (previous_ != &h) h.forward = previous_;
    h.sink = &sink;
    console_bridge::useOutputHandler(&h);
  }
  ~CaptureScope() {
    console_bridge::useOutputHandler(previous_);
    capturingHandler().sink = nullptr;
  }
  CaptureScope(const CaptureScope&) = delete;
  CaptureScope& operator=(const CaptureScope&) = delete;
  /// The handler that was active before.
  console_bridge::OutputHandler* previous() const { return previous_; }

 private:
  console_bridge::OutputHandler* previous_;
};

/// Parses @p xml with urdfdom. Its messages are captured: on failure they go
/// into the error, on success they are passed on to the previous handler.
inline urdf::ModelInterfaceSharedPtr parse(const std::string& xml) {
  std::vector<LogMessage> messages;
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  console_bridge::OutputHandler* previous = nullptr;
  {
    CaptureScope scope(messages);
    previous = scope.previous();
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      exception_text = e.what();
    }
  }
  if (!model) {
    std::string why;
    for (const auto& m : messages)
      if (m.level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) why += (why.empty() ? "" : "; ") + m.text;
    if (!exception_text.empty()) why += (why.empty() ? "" : "; ") + exception_text;
    fail(UrdfErrorCode::kMalformed, "urdfdom could not parse the URDF" + (why.empty() ? "" : ": " + why));
  }
  if (previous)
    for (const auto& m : messages)
      if (m.level >= console_bridge::getLogLevel()) previous->log(m.text, m.level, m.file.c_str(), m.line);
  return model;
}

/// Owns a parsed model; on destruction it empties the links' child lists. urdfdom
/// links own their children through shared_ptr, so a URDF whose links form a
/// cycle of parents would otherwise never be freed.
struct ParsedModel {
  urdf::ModelInterfaceSharedPtr model;  ///< The parsed model (never null).
  ParsedModel(const ParsedModel&) = delete;
  ParsedModel& operator=(const ParsedModel&) = delete;
  explicit ParsedModel(urdf::ModelInterfaceSharedPtr m) : model(std::move(m)) {}
  ~ParsedModel() {
    if (!model) return;
    for (auto& entry : model->links_) {
      if (!entry.second) continue;
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
    }
  }
};

inline Pose<double> toPose(const urdf::Pose& p) {
  return poseFromQuaternion<double>(Vector3<double>(p.position.x, p.position.y, p.position.z), p.rotation.w,
                                    p.rotation.x, p.rotation.y, p.rotation.z);
}

inline const char* typeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

}  // namespace urdf_io
}  // namespace detail
}  // namespace inhand
