// What a preview adds to the viewport besides the object: stand-in agents drawn as simple
// bodies (base, head, arm chains with palms) and lines (gaze, walking path, a viewpoint).
// Plain data: the previews fill it from the runtime's state, the viewport draws it.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "views/glyphs.h"

namespace somod::modeler {

/// One agent as the viewport draws it, in the object frame (the preview's world), metres.
struct AgentFigure {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< on the floor, x forward, z up
  double radius = 0.25;                                    ///< footprint
  double shoulderHeight = 1.4;                             ///< top of the trunk above the base
  Eigen::Vector3d head = Eigen::Vector3d::Zero();          ///< centre between the eyes
  Eigen::Vector3d gaze = Eigen::Vector3d::UnitX();         ///< unit
  std::vector<std::vector<Eigen::Vector3d>> arms;          ///< shoulder, joints, palm
  std::vector<bool> holding;                               ///< per arm: a hand holds something
  /// Per arm: the palm frame (x where the fingers point, the grasp point at the origin) and
  /// the 16 finger joint angles (radians, docs/format.md order). Without them (an empty
  /// list) palms are drawn as balls.
  std::vector<Eigen::Isometry3d> palms;
  std::vector<std::vector<double>> fingers;
};

/// Everything one preview draws.
struct PreviewOverlay {
  std::vector<AgentFigure> agents;
  Lines lines;
  bool empty() const { return agents.empty() && lines.points.empty(); }
};

}  // namespace somod::modeler

namespace somod::modeler {

/// The solid parts of a figure, object frame: trunk, head and arm segments; and the palms.
struct FigureMeshes {
  runtime::Mesh body;
  runtime::Mesh palms;      ///< palms of free hands
  runtime::Mesh heldPalms;  ///< palms of hands that hold something
};

/// One solid piece of a figure: a cylinder along its pose's z (radius, length metres,
/// centred on the pose) or a sphere (radius metres) at the pose.
struct FigurePiece {
  enum class Shape { Cylinder, Sphere };
  enum class Role { Body, Palm, HeldPalm };
  Shape shape = Shape::Sphere;
  Role role = Role::Body;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double radius = 0.0;
  double length = 0.0;
};

/// The pieces of a figure (a capsule-like trunk, a sphere head with a nose, rods and joint
/// balls for the arms, palms as balls where the figure has no hands), object frame. A
/// coarse figure, for one a few pixels tall, has no joint balls and palms instead of hands.
std::vector<FigurePiece> figurePieces(const AgentFigure& figure, bool coarse = false);

/// True when arm's hand is drawn with its fingers (the figure has its palm frame).
bool hasHand(const AgentFigure& figure, std::size_t arm);

/// Tessellates a figure's pieces, and its hands with their finger postures.
FigureMeshes figureMeshes(const AgentFigure& figure);

}  // namespace somod::modeler
