#include "single_layer.hpp"

#include <numbers>

#include "kernel_apply.hpp"
#include "singular_quadrature.hpp"

namespace caps::bem {

SingleLayer::SingleLayer(const SurfaceMesh& mesh, SingleLayerOptions opt) : tri_(mesh.tri), opt_(opt) {
  incident_.resize(mesh.num_nodes());
  for (int n = 0; n < mesh.num_nodes(); ++n) incident_[n] = mesh.incident(n);
}

void SingleLayer::velocity(const Points& x, const Points& F, Points& u) const {
  disturbance(x, F, u);
  for (std::size_t n = 0; n < x.size(); ++n) u[n].x() += opt_.shear_rate * x[n].y();
}

void SingleLayer::disturbance(const Points& x, const Points& F, Points& u) const {
  const int nn = static_cast<int>(x.size());
  // Nodal one-third areas and densities q = F/A, stored as structure of arrays for the loop.
  std::vector<double> A(nn, 0.0), tri_area(tri_.size());
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    const auto& v = tri_[t];
    tri_area[t] = 0.5 * (x[v[1]] - x[v[0]]).cross(x[v[2]] - x[v[0]]).norm();
    for (int k = 0; k < 3; ++k) A[v[k]] += tri_area[t] / 3.0;
  }
  std::vector<double> px(nn), py(nn), pz(nn), qx(nn), qy(nn), qz(nn), Qx(nn), Qy(nn), Qz(nn);
  for (int n = 0; n < nn; ++n) {
    px[n] = x[n].x(), py[n] = x[n].y(), pz[n] = x[n].z();
    qx[n] = F[n].x() / A[n], qy[n] = F[n].y() / A[n], qz[n] = F[n].z() / A[n];
    Qx[n] = F[n].x(), Qy[n] = F[n].y(), Qz[n] = F[n].z();  // q_n A_n
  }
  const auto& rule = duffy_rule(opt_.duffy_order);
  const bool wall = opt_.wall;
  u.resize(nn);
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < nn; ++i) {
    const double x1 = px[i], x2 = py[i], x3 = pz[i];
    double ux = 0, uy = 0, uz = 0;
    // Vertex rule over every node but the target: free-space (+ image) parts.
    auto free_range = [&](int n0, int n1) {
#pragma omp simd reduction(+ : ux, uy, uz)
      for (int n = n0; n < n1; ++n)
        stokeslet_apply(x1 - px[n], x2 - py[n], x3 - pz[n], Qx[n], Qy[n], Qz[n], ux, uy, uz);
    };
    free_range(0, i);
    free_range(i + 1, nn);
    if (wall) {
      double wx = 0, wy = 0, wz = 0;
#pragma omp simd reduction(+ : wx, wy, wz)
      for (int n = 0; n < nn; ++n)
        blake_image_apply(x1, x2, x3, px[n], py[n], pz[n], Qx[n], Qy[n], Qz[n], wx, wy, wz);
      ux += wx, uy += wy, uz += wz;
    }
    // Adjacent triangles: remove their vertex-rule share of the free-space part and integrate
    // them with the Duffy rule instead.
    for (const auto& inc : incident_[i]) {
      const auto& v = tri_[inc.tri];
      const int j1 = v[(inc.local + 1) % 3], j2 = v[(inc.local + 2) % 3];
      const double w3 = tri_area[inc.tri] / 3.0;
      for (int j : {j1, j2})
        stokeslet_apply(x1 - px[j], x2 - py[j], x3 - pz[j], -qx[j] * w3, -qy[j] * w3, -qz[j] * w3,
                        ux, uy, uz);
      const Vec3 e1 = x[j1] - x[i], e2 = x[j2] - x[i];
      const double twoA = 2.0 * tri_area[inc.tri];
      for (const auto& p : rule) {
        const Vec3 r = -(p.b1 * e1 + p.b2 * e2);  // x₀ − y
        const double b0 = 1.0 - p.b1 - p.b2, w = p.w * twoA;
        stokeslet_apply(r.x(), r.y(), r.z(), w * (b0 * qx[i] + p.b1 * qx[j1] + p.b2 * qx[j2]),
                        w * (b0 * qy[i] + p.b1 * qy[j1] + p.b2 * qy[j2]),
                        w * (b0 * qz[i] + p.b1 * qz[j1] + p.b2 * qz[j2]), ux, uy, uz);
      }
    }
    const double s = 1.0 / (8.0 * std::numbers::pi * opt_.viscosity);
    u[i] = Vec3(ux, uy, uz) * s;
  }
}

}  // namespace caps::bem
