#include "predictor_rhs.hpp"

#include <vector>

#include "advection_rows.hpp"

namespace caps::ft {

namespace {

// advection_rows' sink: stores Nⁿ over Nⁿ⁻¹ and the right-hand side of each face from both. No
// branch in the per-face calls, so that the rows vectorise: Base and First are template
// arguments. Each face reads its Nⁿ⁻¹ before it stores Nⁿ there; on the first step it takes
// Nⁿ in its place.
template <bool Base, bool First>
struct RhsSink {
  const Velocity *u, *f;
  const Field* p;
  Velocity *N, *R;
  double a2, rho, c1, c0, cb, ix, iy, iz;  // cb: −U_top/(L_y 2Δx), the base-flow factor
  PlaneRange fp;                           // the planes of f that may be nonzero
  const double* zeros;                     // a row of zeros, read in place of f elsewhere
  // Current rows: the field's own, its output rows, and the pressure rows of its gradient.
  const double *U = nullptr, *W = nullptr, *V = nullptr, *Fu = nullptr, *Fw = nullptr,
               *Fv = nullptr, *P = nullptr, *Pn = nullptr;
  double *Nu = nullptr, *Nw = nullptr, *Nv = nullptr, *Ru = nullptr, *Rw = nullptr, *Rv = nullptr;
  double cu = 0.0;

  void cells(int j, int k) {
    const Grid& g = u->u.g;
    const std::size_t o = g.at(0, j, k);
    U = &u->u.data[o];
    W = &u->w.data[o];
    Fu = fp.contains(j) ? &f->u.data[o] : zeros;
    Fw = fp.contains(j) ? &f->w.data[o] : zeros;
    Nu = &N->u.data[o];
    Nw = &N->w.data[o];
    Ru = &R->u.data[o];
    Rw = &R->w.data[o];
    P = &p->data[o];
    Pn = &p->data[g.at(0, j, k == 0 ? g.nz - 1 : k - 1)];  // k − 1: ∂z p on the z-faces
    cu = cb * (j + 0.5) * g.dy();  // add_shear_advection's U(y) factor, cell-centred
  }
  void put_u(int i, int im, int ip, double nu) {
    if constexpr (Base) nu += cu * (U[ip] - U[im]);
    const double np = First ? nu : Nu[i];
    Nu[i] = nu;
    double ru = a2 * U[i] - rho * (c1 * nu + c0 * np) + Fu[i];
    ru += (P[i] - P[im]) * ix;
    Ru[i] = ru;
  }
  void put_w(int i, int im, int ip, double nw) {
    if constexpr (Base) nw += cu * (W[ip] - W[im]);
    const double np = First ? nw : Nw[i];
    Nw[i] = nw;
    double rw = a2 * W[i] - rho * (c1 * nw + c0 * np) + Fw[i];
    rw += (P[i] - Pn[i]) * iz;
    Rw[i] = rw;
  }
  void faces(int j, int k) {
    const Grid& g = u->u.g;
    const std::size_t o = g.at(0, j, k);
    V = &u->v.data[o];
    Fv = fp.contains(j) ? &f->v.data[o] : zeros;
    Nv = &N->v.data[o];
    Rv = &R->v.data[o];
    P = &p->data[o];
    Pn = &p->data[g.at(0, j - 1, k)];  // j − 1: ∂y p on the y-faces
    cu = cb * j * g.dy();              // on the y-face
  }
  void put_v(int i, int im, int ip, double nv) {
    if constexpr (Base) nv += cu * (V[ip] - V[im]);
    const double np = First ? nv : Nv[i];
    Nv[i] = nv;
    double rv = a2 * V[i] - rho * (c1 * nv + c0 * np) + Fv[i];
    rv += (P[i] - Pn[i]) * iy;
    Rv[i] = rv;
  }
};

}  // namespace

void predictor_rhs(const Velocity& u, const Velocity& f, const Field& p, const PredictorTerms& t,
                   AdvectionWork& work, Velocity& N, Velocity& rhs) {
  const Grid& g = u.u.g;
  // The scalings of add_shear_advection (s = −1) and add_gradient (s = −1).
  const double cb = -1.0 * t.U_top / g.Ly / (2.0 * g.dx());
  const std::vector<double> zeros(static_cast<std::size_t>(g.nx), 0.0);
  auto pass = [&](auto sink) {
    sink = {&u, &f, &p, &N, &rhs, t.a2, t.rho, 1.0 + 0.5 * t.r, -0.5 * t.r, cb, -1.0 / g.dx(),
            -1.0 / g.dy(), -1.0 / g.dz(), t.f_planes, zeros.data()};
    advection_rows(u, work, sink);
  };
  if (t.U_top != 0.0) {
    if (t.first) pass(RhsSink<true, true>{}); else pass(RhsSink<true, false>{});
  } else {
    if (t.first) pass(RhsSink<false, true>{}); else pass(RhsSink<false, false>{});
  }
  // The wall faces of v: Nⁿ = 0 there, and the right-hand side as assembled from it (the solves
  // read only the interior planes).
  const double c1 = 1.0 + 0.5 * t.r, c0 = -0.5 * t.r;
  for (int j : {0, g.ny}) {
    const std::size_t o = g.at(0, j, 0);
    for (std::size_t m = o; m < o + g.plane(); ++m) {
      const double pv = t.first ? 0.0 : N.v.data[m];
      N.v.data[m] = 0.0;
      const double fv = t.f_planes.contains(j) ? f.v.data[m] : 0.0;
      rhs.v.data[m] = t.a2 * u.v.data[m] - t.rho * (c1 * 0.0 + c0 * pv) + fv;
    }
  }
}

}  // namespace caps::ft
