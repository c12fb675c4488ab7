// caps_box_strain S12 H [LX LY LZ]: the rate of strain E'₁₂ that the front-tracking box (its
// periodic images, the bottom wall's image of the capsule itself and the top wall) adds at a
// capsule of stresslet S₁₂ held at height H, from the point-stresslet model of
// common/theory/box_correction.hpp, by central differences of the velocity. By Faxén's law for
// the stresslet, S = (20/3)πμa³(E + E') + O(a²∇²E'), so the box changes a rigid sphere's S₁₂ by
// the factor 1 + E'₁₂/E₁₂ (E₁₂ = γ̇/2): the correction a calibration against the isolated
// sphere's (10/3)πμγ̇a³ must remove (validation/ft/retraction_calibration.sh).
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "theory/blake_stresslet.hpp"
#include "theory/box_correction.hpp"

using namespace caps;

namespace {

// The box's velocity at x (capsule at (0, H, 0)), less the capsule's own free-space field.
Vec3 box_velocity(const Mat3& S, double H, const theory::BoxSize& box, const Vec3& x) {
  const Vec3 pole(0.0, H, 0.0);
  const double R = 32.0 * std::max({box.Lx, box.Lz, H});
  // Lattice: Richardson over R, 2R, 4R as theory::lattice_images (tail a/R + c/R³).
  Vec3 L[3];
  for (int l = 0; l < 3; ++l) L[l] = theory::windowed_lattice_sum(S, H, x, box, R * (1 << l), false);
  const Vec3 A1 = 2.0 * L[1] - L[0], A2 = 2.0 * L[2] - L[1];
  const Vec3 lattice = (8.0 * A2 - A1) / 7.0;
  const Vec3 self_image = theory::blake_stresslet_velocity(S, pole, x, 1.0, true);
  const double A = box.Lx * box.Lz;
  const Vec3 top_mean = Vec3(S(0, 1), 0.0, S(1, 2)) * (x(1) / (A * box.Ly));
  return lattice + self_image + top_mean + theory::top_wall_modes(S, H, box, x);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 6) {
    std::fprintf(stderr, "usage: caps_box_strain S12 H [LX LY LZ]\n");
    return 2;
  }
  const double S12 = std::atof(argv[1]), H = std::atof(argv[2]);
  theory::BoxSize box;
  if (argc == 6) box = {std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5])};
  Mat3 S = Mat3::Zero();
  S(0, 1) = S(1, 0) = S12;
  const double d = 0.05;
  const Vec3 c(0.0, H, 0.0), ex(d, 0, 0), ey(0, d, 0);
  const double dux_dy = (box_velocity(S, H, box, c + ey)(0) - box_velocity(S, H, box, c - ey)(0)) / (2 * d);
  const double duy_dx = (box_velocity(S, H, box, c + ex)(1) - box_velocity(S, H, box, c - ex)(1)) / (2 * d);
  const double E12 = 0.5 * (dux_dy + duy_dx);
  std::printf("E12_box %.6g\nrelative %.6g\n", E12, E12 / 0.5);
  return 0;
}
