/*
 * light_support.h: emitter geometry for the light tests, written as OBJ into a test folder.
 * ball_light_obj(): a UV sphere of outward-facing triangles (as Sponza's light is), each
 * triangle with vertices of its own (no shared indices: grouping must go by position).
 * write_lamp_scene(): NAME.obj (given), NAME.mtl (material "lamp" emitting Ke) and NAME.json, a
 * scene of that one mesh; returns the scene file.
 */
#pragma once
#include <array>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/math.h"
#include "support.h"

namespace icr::test {

struct BallLight {
  std::string obj;                             // the OBJ text, material "lamp" from ball.mtl
  std::vector<std::array<Vec3, 3>> triangles;  // as written, outward-facing
};

inline std::filesystem::path write_lamp_scene(const TempDir& dir, const std::string& name, const std::string& obj,
                                              const std::string& ke) {
  dir.write(name + ".obj", obj);
  dir.write(name + ".mtl", "newmtl lamp\nKd 0 0 0\nKe " + ke + "\n");
  return dir.write(name + ".json", R"({
    "camera": {"eye": [0, 0.5, 3], "look_at": [0, 0.5, 0], "fov": 40, "width": 8, "height": 8},
    "meshes": [{"file": ")" + name + R"(.obj"}]
  })");
}

inline BallLight ball_light_obj(Vec3 centre, float radius, int rings = 8, int segments = 16) {
  auto at = [&](int i, int j) {
    const float theta = kPi * float(i) / float(rings), phi = 2 * kPi * float(j % segments) / float(segments);
    return centre + Vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)) * radius;
  };
  BallLight ball;
  std::ostringstream obj;
  obj.precision(9);  // floats written exactly: equal corners read back equal
  obj << "mtllib ball.mtl\nusemtl lamp\n";
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const Vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      for (std::array<Vec3, 3> t : {std::array<Vec3, 3>{a, d, c}, std::array<Vec3, 3>{a, c, b}}) {
        const Vec3 normal = cross(t[1] - t[0], t[2] - t[0]);
        if (length(normal) < 1e-6f * radius * radius) continue;  // the poles' degenerate halves
        if (dot(normal, t[0] - centre) < 0) std::swap(t[1], t[2]);
        ball.triangles.push_back(t);
        for (const Vec3& v : t) obj << "v " << v.x << " " << v.y << " " << v.z << "\n";
        const size_t k = ball.triangles.size() * 3;
        obj << "f " << k - 2 << " " << k - 1 << " " << k << "\n";
      }
    }
  ball.obj = obj.str();
  return ball;
}

}  // namespace icr::test
