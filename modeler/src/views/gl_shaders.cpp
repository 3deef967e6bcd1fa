#include "views/gl_shaders.h"

namespace somod::modeler {

const char* const kPhongVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in mat4 model;
layout(location = 6) in mat3 normalMatrix;
layout(location = 9) in vec3 color;
layout(location = 10) in vec3 tint;
layout(location = 11) in vec4 coefficients;
uniform mat4 viewProjection;
out vec3 worldPosition;
out vec3 worldNormal;
flat out vec3 surfaceColor;
flat out vec3 surfaceTint;
flat out vec4 surfaceCoefficients;
void main() {
  vec4 p = model * vec4(position, 1.0);
  worldPosition = p.xyz;
  worldNormal = normalMatrix * normal;
  surfaceColor = color;
  surfaceTint = tint;
  surfaceCoefficients = coefficients;
  gl_Position = viewProjection * p;
}
)";

// Phong with the parts' own coefficients: a headlight plus a fixed key light from above.
const char* const kPhongFragment = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
flat in vec3 surfaceColor;
flat in vec3 surfaceTint;
flat in vec4 surfaceCoefficients;
uniform vec3 eye;
out vec4 fragColor;
vec3 light(vec3 n, vec3 v, vec3 l, float strength) {
  float d = max(dot(n, l), 0.0);
  vec3 r = reflect(-l, n);
  float s = d > 0.0 ? pow(max(dot(r, v), 0.0), surfaceCoefficients.w) : 0.0;
  return strength * (surfaceCoefficients.y * d * surfaceColor +
                     surfaceCoefficients.z * s * vec3(1.0));
}
void main() {
  vec3 v = normalize(eye - worldPosition);
  vec3 n = normalize(worldNormal);
  if (dot(n, v) < 0.0) n = -n;
  vec3 c = surfaceCoefficients.x * surfaceColor + light(n, v, v, 0.65) +
           light(n, v, normalize(vec3(0.3, 0.5, 1.0)), 0.55);
  fragColor = vec4(c + surfaceTint, 1.0);
}
)";

const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 viewProjection;
out vec3 lineColor;
void main() {
  lineColor = color;
  gl_Position = viewProjection * vec4(position, 1.0);
}
)";

const char* const kLineFragment = R"(#version 330 core
in vec3 lineColor;
out vec4 fragColor;
void main() { fragColor = vec4(lineColor, 1.0); }
)";

}  // namespace somod::modeler
