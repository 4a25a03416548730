// gimbal_demo tests: the demo's orientation adapter, without a window. Checks that the ring chain the
// renderer draws is the rotation from_euler builds, that the lock state is reported at every exact
// lock value (all 24 conventions) and nowhere near it, that the rings the panel calls coplanar are,
// that names round-trip, and that the three interpolations meet the keys.
#include "cli.hpp"
#include "orientation.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

using namespace gimbal_demo;

namespace {
int failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok && failures++ < 20) std::printf("FAIL: %s\n", what.c_str());
}
vec3 e(int a) { return {a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0}; }
std::string str(const angles_deg& a) { return format_angle(a[0]) + "," + format_angle(a[1]) + "," + format_angle(a[2]); }
}  // namespace

int main() {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> any(-180.0, 180.0);
  long locked_cases = 0;
  for (int frame = 0; frame < 2; ++frame)
    for (const auto& seq : sequences()) {
      const convention c{seq, frame == 1};
      const std::string name = name_of(c);
      convention back;
      std::string error;
      check(parse_convention(name, back, error) && back == c, "name round trip " + name);

      for (int i = 0; i < 200; ++i) {
        const angles_deg a{any(rng), any(rng), any(rng)};
        const gimbal_chain g = make_chain(a, c);
        check(orient::same_rotation(g.frame[2], from_angles(a, c), 1e-14),
              name + " " + str(a) + ": the inner ring's frame is not from_euler's rotation");
      }
      for (int which = 0; which < 2; ++which)
        for (int a0 = -180; a0 <= 180; a0 += 5)
          for (int a2 = -180; a2 <= 180; a2 += 7) {
            const angles_deg a{double(a0), lock_angle_deg(c, which), double(a2)};
            const lock_state s = lock_of(a, c);
            ++locked_cases;
            check(s.locked && s.coplanar_rings[0] == 0 && s.coplanar_rings[1] == 1, name + " " + str(a) + ": lock not reported");
            // The rings called coplanar are: ring r lies in span(axis r, axis r+1) of its frame
            // (the inner ring's second axis is the one not in {axis 1, axis 2}), as scene.cpp draws them.
            const gimbal_chain g = make_chain(a, c);
            const vec3 n0 = rotate(g.frame[0], orient::cross(e(g.axis[0]), e(g.axis[1])));
            const vec3 n1 = rotate(g.frame[1], orient::cross(e(g.axis[1]), e(g.axis[2])));
            check(orient::norm(orient::cross(n0, n1)) < 1e-12,
                  name + " " + str(a) + ": outer and middle rings not coplanar at lock");
            const extraction x = extract(from_angles(a, c), c, a);
            check(x.available && x.gimbal_lock && x.canonical[2] == 0.0, name + " " + str(a) + ": to_euler at lock");
            check(orient::same_rotation(from_angles(x.continuous, c), from_angles(a, c), 1e-12),
                  name + " " + str(a) + ": continuity-preserving result is another rotation");
            for (double off : {-0.001, 0.001}) {
              const angles_deg b{a[0], a[1] + off, a[2]};
              check(!lock_of(b, c).locked, name + " " + str(b) + ": lock reported 0.001 degree away");
            }
          }

      // Interpolation: all three methods hit the keys at integer times.
      key_set ks{c, {{-40, 10, -20}, {100, 55, 60}, {170, -35, 150}}};
      const interpolator in(ks);
      for (int m = 0; m < method_count; ++m)
        for (std::size_t k = 0; k < ks.keys.size(); ++k)
          check(orient::same_rotation(in.at(static_cast<method>(m), static_cast<double>(k)), from_angles(ks.keys[k], c), 1e-12),
                name + " " + method_name(static_cast<method>(m)) + ": misses key " + std::to_string(k));
    }
  for (const char* bad : {"", "XY", "XYY", "xYz", "abc", "XYZW"}) {
    convention c;
    std::string error;
    check(!parse_convention(bad, c, error) && !error.empty(), std::string("bad name accepted: '") + bad + "'");
  }
  std::printf("adapter_test: %ld lock cases, %d failures\n", locked_cases, failures);
  return failures == 0 ? 0 : 1;
}
