#include "compare/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace isotrace::viewer {

namespace {

glm::dvec3 v(const Vec3d& a) {
  return {a[0], a[1], a[2]};
}
Vec3d a(const glm::dvec3& v) {
  return {v.x, v.y, v.z};
}

// Rodrigues: `p` turned by `angle` about the unit axis `k`.
glm::dvec3 rotate(const glm::dvec3& p, const glm::dvec3& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return p * c + glm::cross(k, p) * s + k * glm::dot(k, p) * (1.0 - c);
}

constexpr double kPoleMargin = 0.01;
constexpr double kMinDistance = 1e-3;

}  // namespace

Camera orbit(const Camera& camera, double yaw, double pitch) {
  const glm::dvec3 target = v(camera.target), up = glm::normalize(v(camera.up));
  glm::dvec3 offset = v(camera.eye) - target;
  const double distance = glm::length(offset);
  if (distance <= 0.0) return camera;
  // Yaw about up keeps the elevation; a negative angle turns the eye to the left of the mouse,
  // so the scene appears to follow the drag.
  offset = rotate(offset, up, -yaw);
  // Pitch as a change of elevation (the angle from up), clamped short of the poles. A positive
  // turn about right = forward x up carries the eye down (right x -forward = -up'), so the
  // rising eye turns by the negative of the elevation it loses.
  const double elevation = std::acos(std::clamp(glm::dot(offset / distance, up), -1.0, 1.0));
  const double wanted = std::clamp(elevation - pitch, kPoleMargin, M_PI - kPoleMargin);
  glm::dvec3 right = glm::cross(-offset, up);
  if (glm::length(right) > 0.0) {
    right = glm::normalize(right);
    offset = rotate(offset, right, wanted - elevation);
  }
  Camera out = camera;
  out.eye = a(target + glm::normalize(offset) * distance);
  return out;
}

Camera pan(const Camera& camera, double dx, double dy) {
  const glm::dvec3 eye = v(camera.eye), target = v(camera.target);
  const double distance = glm::length(target - eye);
  if (distance <= 0.0) return camera;
  const glm::dvec3 forward = (target - eye) / distance;
  const glm::dvec3 right = glm::normalize(glm::cross(forward, v(camera.up)));
  const glm::dvec3 up = glm::cross(right, forward);
  const double view_height = 2.0 * distance * std::tan(camera.fov_y * M_PI / 360.0);
  // The camera moves against the drag, so the scene moves with it.
  const glm::dvec3 shift = (-dx * right - dy * up) * view_height;
  Camera out = camera;
  out.eye = a(eye + shift);
  out.target = a(target + shift);
  return out;
}

Camera zoom(const Camera& camera, double factor) {
  const glm::dvec3 target = v(camera.target), offset = v(camera.eye) - target;
  const double distance = glm::length(offset);
  if (distance <= 0.0 || !(factor > 0.0)) return camera;
  Camera out = camera;
  out.eye = a(target + offset / distance * std::max(distance * factor, kMinDistance));
  return out;
}

}  // namespace isotrace::viewer
