// The viewport's GLSL 3.30 programs: instanced Phong meshes and coloured lines.
#pragma once

namespace somod::modeler {

/// Attribute locations of the mesh program. A mesh's vertices feed position and normal;
/// every other attribute is per instance (divisor 1), so one draw call places many copies.
enum MeshAttribute : unsigned {
  kPosition = 0,
  kNormal = 1,
  kModel = 2,         ///< mat4, locations 2 to 5
  kNormalMatrix = 6,  ///< mat3, locations 6 to 8
  kColor = 9,         ///< vec3, linear RGB
  kTint = 10,         ///< vec3 added to the colour (selection)
  kCoefficients = 11  ///< vec4: ambient, diffuse, specular, shininess
};
/// Floats per instance: mat4 + mat3 + colour + tint + coefficients.
constexpr int kInstanceFloats = 16 + 9 + 3 + 3 + 4;

extern const char* const kPhongVertex;
extern const char* const kPhongFragment;
extern const char* const kLineVertex;
extern const char* const kLineFragment;

}  // namespace somod::modeler
