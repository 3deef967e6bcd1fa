// Agent bodies: what a world's agent "body" says once its preset is applied. Presets live
// in resources/bodies/NAME.json ("format": "somod-body"); a world names one and may
// override any member (a JSON merge patch, RFC 7386).
#pragma once

#include <string>
#include <vector>

#include "somod/formats/common.h"
#include "somod/formats/diagnostics.h"
#include "somod/formats/export.h"

namespace somod::formats {

/// One revolute joint of an arm chain. At zero angles the arm points along the body's +x.
struct JointSpec {
  std::string name;
  Vec3 axis = Vec3::UnitZ();   ///< rotation axis in the joint's frame
  Vec3 offset = Vec3::Zero();  ///< from the previous joint (or the shoulder), metres
  double min = -M_PI;          ///< radians
  double max = M_PI;           ///< radians
  double speed = 2.0;          ///< rad/s
};

/// One arm: a joint chain from the shoulder, ending at the palm (tool point).
struct ArmSpec {
  Hand side = Hand::Right;
  Vec3 shoulder = Vec3::Zero();  ///< in the body frame (x forward, y left, z up), metres
  std::vector<JointSpec> joints;
  Vec3 tool = Vec3::Zero();  ///< palm centre from the last joint, metres
  std::vector<double> rest;  ///< joint angles of the rest pose, radians
  double handSpeed = 0.5;    ///< m/s of the palm while reaching
  double fingerSpeed = 3.0;  ///< rad/s of the finger joints
};

/// The head: a pan/tilt unit carrying two eyes that verge.
struct HeadSpec {
  double height = 1.6;                          ///< eye height above the floor, metres
  double forward = 0.05;                        ///< eyes ahead of the body centre, metres
  double baseline = 0.065;                      ///< distance between the eyes, metres
  double panMin = -1.4, panMax = 1.4;           ///< radians, about z, relative to the body
  double tiltMin = -1.2, tiltMax = 0.6;         ///< radians, negative looks down
  double vergenceMin = 0.0, vergenceMax = 0.6;  ///< radians, angle between the lines of sight
  double speed = 3.0;                           ///< rad/s of pan and tilt
  double vergenceSpeed = 2.0;                   ///< rad/s
};

/// A whole body.
struct BodySpec {
  std::string preset;             ///< the preset it came from
  std::string kind = "humanoid";  ///< "humanoid" or "stereo_head_robot" (drawing, defaults)
  double radius = 0.25;           ///< footprint, metres
  double height = 1.75;           ///< metres
  double speed = 1.0;             ///< walking speed, m/s
  double turnSpeed = 2.0;         ///< rad/s
  double mass = 70.0;             ///< kilograms
  HeadSpec head;
  std::vector<ArmSpec> arms;  ///< left and right
};

/// Resolves an agent's "body" as written in a world (a preset name, or an object with
/// "preset" and overrides) against the preset folder, then reads it. Diagnostics point at
/// the world's member (pointer) or at the preset file.
SOMOD_FORMATS_EXPORT BodySpec resolveBody(const Json& body, const std::string& presetDir,
                                          const std::string& file, const std::string& pointer,
                                          Diagnostics& diagnostics);

/// Reads a body from complete JSON (a preset file's content with overrides applied).
SOMOD_FORMATS_EXPORT BodySpec readBody(const Json& json, const std::string& file,
                                       const std::string& pointer, Diagnostics& diagnostics);

/// The names of the presets in a folder (files NAME.json), sorted.
SOMOD_FORMATS_EXPORT std::vector<std::string> bodyPresets(const std::string& presetDir);

}  // namespace somod::formats
