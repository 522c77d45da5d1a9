// The perspective camera of the spacetime pictures (see camera.h).
#include "spacetime/camera.h"

#include <cmath>

namespace spacetime {

vec3 cross(vec3 a, vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

vec3 normalised(vec3 a)
{
    double n = std::sqrt(dot(a, a));
    return n > 0 ? (1 / n) * a : a;
}

camera camera::looking_at(vec3 eye, vec3 target, vec3 sky, double focal, double cx, double cy)
{
    camera c;
    c.position = eye;
    c.forward = normalised(target - eye);
    c.right = normalised(cross(sky, c.forward));
    c.up = cross(c.forward, c.right);
    c.focal = focal, c.cx = cx, c.cy = cy;
    return c;
}

vec3 camera::to_view(vec3 p) const
{
    vec3 d = p - position;
    return {dot(d, right), dot(d, up), dot(d, forward)};
}

std::optional<projected> camera::project_view(vec3 v) const
{
    if (!(v.z > near)) return std::nullopt;
    return projected{cx + focal * v.x / v.z, cy - focal * v.y / v.z, v.z};
}

std::optional<projected> camera::project(vec3 p) const { return project_view(to_view(p)); }

}  // namespace spacetime
