// Geometry of what the viewport draws besides parts: agent footprints, arrows, hand glyphs,
// action axes and ranges, the floor grid. Solid glyphs are meshes (tessellated with the
// runtime's primitives); thin ones are line lists. All in metres.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "somod/runtime/geometry.h"

namespace somod::modeler {

/// Coloured line segments: pairs of points.
struct Lines {
  std::vector<Eigen::Vector3f> points;  ///< metres; two per segment
  std::vector<Eigen::Vector3f> colors;  ///< linear RGB, one per point
  /// Adds one segment.
  void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3f& color);
  /// Adds a polyline through the points.
  void strip(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3f& color);
};

/// A solid arrow from tail to head (shaft radius in metres; the head is 3x wider).
runtime::Mesh arrowMesh(const Eigen::Vector3d& tail, const Eigen::Vector3d& head, double radius);

/// An agent's footprint at the origin, facing +x: a disc of radius 0.25 m and two feet.
runtime::Mesh footprintMesh();

/// A stylised right hand, palm down (-z), fingers along +x, the grasp point at the origin;
/// joints are the 16 posture angles (radians, docs/format.md order), or empty for open.
runtime::Mesh handMesh(const std::vector<double>& joints);

/// A placement whose +x is direction (unit), with z as close to up as possible.
Eigen::Isometry3d frameAlong(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);

/// Points of an arc about axis through centre, from angle a0 to a1 (radians), starting at
/// the direction start (perpendicular to axis), radius metres.
std::vector<Eigen::Vector3d> arcPoints(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                                       const Eigen::Vector3d& start, double radius, double a0,
                                       double a1, int segments = 48);

/// A square grid on the floor (z = 0) with lines every step metres out to half metres.
Lines floorGrid(double half, double step);

}  // namespace somod::modeler
