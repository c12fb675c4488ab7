#include "double_layer.hpp"

#include <numbers>

namespace caps::bem {

DoubleLayer::DoubleLayer(const std::vector<Triangle>& tri, const Points& x, bool wall)
    : wall_(wall), N_(x.size(), Vec3::Zero()) {
  for (const auto& v : tri) {
    const Vec3 nA = (x[v[1]] - x[v[0]]).cross(x[v[2]] - x[v[0]]) / 6.0;  // n A / 3
    for (int k = 0; k < 3; ++k) N_[v[k]] += nA;
  }
  const std::size_t nn = x.size();
  px_.resize(nn), py_.resize(nn), pz_.resize(nn), Nx_.resize(nn), Ny_.resize(nn), Nz_.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) {
    px_[n] = x[n].x(), py_[n] = x[n].y(), pz_[n] = x[n].z();
    Nx_[n] = N_[n].x(), Ny_[n] = N_[n].y(), Nz_[n] = N_[n].z();
  }
}

void DoubleLayer::apply(const Points& u, Points& out) const {
  out.resize(u.size());
  apply(u.data()->data(), out.data()->data());
}

void DoubleLayer::apply(const double* u, double* out) const {
  const int nn = num_nodes();
  const double* px = px_.data();
  const double* py = py_.data();
  const double* pz = pz_.data();
  const double* Nx = Nx_.data();
  const double* Ny = Ny_.data();
  const double* Nz = Nz_.data();
  const double s = 1.0 / (8.0 * std::numbers::pi);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < nn; ++i) {
    const double y1 = px[i], y2 = py[i], y3 = pz[i];
    const double u1 = u[3 * i], u2 = u[3 * i + 1], u3 = u[3 * i + 2];
    double ox = 0, oy = 0, oz = 0;
    // Free-space part: u_i T_ijk n_k = −6 (r·d)(r·N) r_j / r⁵, r = x_m − x₀, d = u_m − u₀.
    // The term m = i is zero (d = 0) but 0/0 in floating point, hence the two ranges.
    auto free_range = [&](int n0, int n1) {
#pragma omp simd reduction(+ : ox, oy, oz)
      for (int m = n0; m < n1; ++m) {
        const double rx = px[m] - y1, ry = py[m] - y2, rz = pz[m] - y3;
        const double dx = u[3 * m] - u1, dy = u[3 * m + 1] - u2, dz = u[3 * m + 2] - u3;
        const double ir2 = 1.0 / (rx * rx + ry * ry + rz * rz);
        const double c = -6.0 * (rx * dx + ry * dy + rz * dz) * (rx * Nx[m] + ry * Ny[m] + rz * Nz[m]) *
                         ir2 * ir2 * std::sqrt(ir2);
        ox += c * rx, oy += c * ry, oz += c * rz;
      }
    };
    free_range(0, i);
    free_range(i + 1, nn);
    if (wall_) {
      // Image part: regular while the surface is above the wall; the m = i term is zero.
#pragma omp simd reduction(+ : ox, oy, oz)
      for (int m = 0; m < nn; ++m)
        blake_image_T_apply(px[m], py[m], pz[m], y1, y2, y3, u[3 * m] - u1, u[3 * m + 1] - u2,
                            u[3 * m + 2] - u3, Nx[m], Ny[m], Nz[m], ox, oy, oz);
    }
    out[3 * i] = s * ox, out[3 * i + 1] = s * oy, out[3 * i + 2] = s * oz;
  }
}

}  // namespace caps::bem
