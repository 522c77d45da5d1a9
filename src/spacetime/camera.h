// A small perspective camera for the spacetime pictures: points of a 3-space (the tangent
// space of the viewer, or the Klein coordinates of H^3) to screen pixels and a depth.
//
// The camera sits at `position` and looks along `forward`; `right` and `up` span the picture
// plane (an orthonormal basis of Euclidean R^3). A point p is seen at
// (c_x + f d_right / d_forward, c_y - f d_up / d_forward) with d = p - position, when
// d_forward > near. Straight lines stay straight, so a segment needs only its two ends (cut at
// the near plane).
#pragma once

#include <optional>

namespace spacetime {

struct vec3 {
    double x = 0, y = 0, z = 0;
};

inline vec3 operator+(vec3 a, vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(vec3 a, vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator*(double s, vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
vec3 cross(vec3 a, vec3 b);
vec3 normalised(vec3 a);

struct projected {
    double x = 0, y = 0;  // pixels
    double depth = 0;     // distance along the view direction
};

struct camera {
    vec3 position, right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, 1};
    double focal = 1, cx = 0, cy = 0;  // pixels
    double near = 1e-3;

    // Looking from `eye` at `target`, with `sky` pointing up on the screen.
    static camera looking_at(vec3 eye, vec3 target, vec3 sky, double focal, double cx, double cy);

    // The point in camera coordinates (right, up, forward).
    vec3 to_view(vec3 p) const;
    std::optional<projected> project(vec3 p) const;
    // Projects a point given in camera coordinates.
    std::optional<projected> project_view(vec3 v) const;
};

}  // namespace spacetime
