// Ray casts against triangle meshes, for click picking and the cursor position.
#pragma once

#include <optional>

#include "somod/runtime/geometry.h"
#include "views/orbit_camera.h"

namespace somod::modeler {

/// Distance along the ray to the nearest triangle of mesh (ray in the mesh's frame), if any.
std::optional<double> intersectMesh(const Ray& ray, const runtime::Mesh& mesh,
                                    const runtime::Aabb& bounds);

/// Distance along the ray to a box, if the ray meets it.
std::optional<double> intersectBox(const Ray& ray, const runtime::Aabb& box);

/// The ray expressed in another frame (placement maps that frame to the ray's).
Ray toLocal(const Ray& ray, const Eigen::Isometry3d& placement);

}  // namespace somod::modeler
