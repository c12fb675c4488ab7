// predictor_rhs (predictor_rhs.hpp): the one-pass right-hand side of the uniform-μ predictor
// against the composition of the separately tested operators it replaces (advection,
// add_base_advection, the AB2 sum, add_gradient), for both base-flow treatments and the first
// step; and independent of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "operators.hpp"
#include "predictor_rhs.hpp"

using namespace caps::ft;

namespace {

// A field with unrelated values in every entry (the walls of a y-face field included: the
// composition treats them like any other entry).
Field wavy(const Grid& g, Loc loc, double seed) {
  Field f(g, planes_of(g, loc));
  for (std::size_t m = 0; m < f.data.size(); ++m) f.data[m] = std::sin(seed * m + 0.3) + 0.2;
  return f;
}

Velocity wavy_velocity(const Grid& g, double seed) {
  Velocity q(g);
  q.u = wavy(g, Loc::XFace, seed);
  q.v = wavy(g, Loc::YFace, 1.7 * seed);
  q.w = wavy(g, Loc::ZFace, 2.3 * seed);
  std::fill(q.v.data.begin(), q.v.data.begin() + g.plane(), 0.0);  // v = 0 on the walls
  std::fill(q.v.data.end() - g.plane(), q.v.data.end(), 0.0);
  return q;
}

struct Inputs {
  Grid g{12, 10, 6, 6.0, 4.0, 3.0};  // Δx, Δy, Δz all different
  Velocity u = wavy_velocity(g, 0.37), Np = wavy_velocity(g, 0.11), f = wavy_velocity(g, 0.53);
  Field p = wavy(g, Loc::Centre, 0.29);
};

// rhs = a₂u − ρ[(1 + r/2)N − (r/2)Nᵖ] + f − ∇p with N = advection(u) [− L_U u], the old way.
void composition(const Inputs& in, const PredictorTerms& t, Velocity& N, Velocity& rhs) {
  advection(in.u, N);
  if (t.U_top != 0.0) add_base_advection(in.u, t.U_top, -1.0, N);
  const Velocity& Np = t.first ? N : in.Np;
  const double c1 = 1.0 + 0.5 * t.r, c0 = -0.5 * t.r;
  const Field* q[3] = {&in.u.u, &in.u.v, &in.u.w};
  const Field* n[3] = {&N.u, &N.v, &N.w};
  const Field* np[3] = {&Np.u, &Np.v, &Np.w};
  const Field* fc[3] = {&in.f.u, &in.f.v, &in.f.w};
  Field* r[3] = {&rhs.u, &rhs.v, &rhs.w};
  for (int c = 0; c < 3; ++c)
    for (std::size_t m = 0; m < q[c]->data.size(); ++m)
      r[c]->data[m] = t.a2 * q[c]->data[m] - t.rho * (c1 * n[c]->data[m] + c0 * np[c]->data[m]) +
                      fc[c]->data[m];
  add_gradient(in.p, -1.0, rhs);
}

double rel_diff(const Velocity& a, const Velocity& b) {
  double d = 0, s = 0;
  for (auto [x, y] : {std::pair{&a.u, &b.u}, std::pair{&a.v, &b.v}, std::pair{&a.w, &b.w}})
    for (std::size_t m = 0; m < x->data.size(); ++m) {
      d = std::max(d, std::abs(x->data[m] - y->data[m]));
      s = std::max(s, std::abs(y->data[m]));
    }
  return d / s;
}

// predictor_rhs with N holding Nⁿ⁻¹ = in.Np on entry, as FlowSolver keeps it.
void rhs_of(const Inputs& in, const PredictorTerms& t, AdvectionWork& work, Velocity& N,
            Velocity& R) {
  N = in.Np;
  predictor_rhs(in.u, in.f, in.p, t, work, N, R);
}

}  // namespace

TEST(PredictorRhs, IsTheCompositionOfTheOperators) {
  const Inputs in;
  for (double U_top : {0.0, 4.0})
    for (bool first : {false, true}) {
      const PredictorTerms t{2.0 * 0.3 / 0.01, 0.3, 0.7, U_top, first};
      Velocity N(in.g), R(in.g), N0(in.g), R0(in.g);
      AdvectionWork work(in.g);
      rhs_of(in, t, work, N, R);
      composition(in, t, N0, R0);
      // Round-off only: the same formulas, FMA contraction aside.
      EXPECT_LT(rel_diff(N, N0), 1e-14) << "U_top " << U_top << " first " << first;
      EXPECT_LT(rel_diff(R, R0), 1e-14) << "U_top " << U_top << " first " << first;
    }
}

TEST(PredictorRhs, EveryTermCounts) {
  // Each input changes the result: a version that dropped r, Nⁿ⁻¹ (also on the wall faces of
  // v, which are zeroed after being read), f, p or the base flow fails.
  const Inputs in;
  const PredictorTerms t{60.0, 0.3, 0.7, 4.0, false};
  Velocity N(in.g), R(in.g);
  AdvectionWork work(in.g);
  rhs_of(in, t, work, N, R);
  for (int c = 0; c < 6; ++c) {
    Inputs other;
    PredictorTerms t2 = t;
    if (c == 0) t2.r = 0.5;
    if (c == 1) other.Np.w.data[7] += 1.0;
    if (c == 5) other.Np.v.data[3] += 1.0;  // Nⁿ⁻¹ on the bottom wall face, read before Nⁿ = 0 there
    if (c == 2) other.f.v.data[other.g.plane() + 5] += 1.0;  // an interior y-face
    if (c == 3) other.p.data[3] += 1.0;
    if (c == 4) t2.U_top = 0.0;
    Velocity N2(in.g), R2(in.g);
    rhs_of(other, t2, work, N2, R2);
    EXPECT_GT(rel_diff(R2, R), 1e-6) << "term " << c;
  }
}

TEST(PredictorRhs, OneAndTwoThreadsAgreeBitwise) {
  const Inputs in;
  const int saved = omp_get_max_threads();
  Velocity N[2] = {Velocity(in.g), Velocity(in.g)}, R[2] = {Velocity(in.g), Velocity(in.g)};
  for (int nt = 1; nt <= 2; ++nt) {
    omp_set_num_threads(nt);
    AdvectionWork work(in.g);
    rhs_of(in, {60.0, 0.3, 0.7, 4.0, false}, work, N[nt - 1],
                  R[nt - 1]);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(N[0].u.data, N[1].u.data);
  EXPECT_EQ(N[0].v.data, N[1].v.data);
  EXPECT_EQ(R[0].u.data, R[1].u.data);
  EXPECT_EQ(R[0].v.data, R[1].v.data);
  EXPECT_EQ(R[0].w.data, R[1].w.data);
}

TEST(PredictorRhs, ReadsTheForceOnlyOnItsPlanes) {
  // f nonzero on planes 3..5 only: the range 3..5 gives the result of reading every plane, and a
  // range that misses plane 5 does not (the force there is left out).
  Inputs in;
  for (Field* c : {&in.f.u, &in.f.v, &in.f.w})
    for (std::size_t m = 0; m < c->data.size(); ++m)
      if (m < 3 * in.g.plane() || m >= 6 * in.g.plane()) c->data[m] = 0.0;
  PredictorTerms t{60.0, 0.3, 0.7, 4.0, false};
  Velocity N(in.g), R(in.g), N2(in.g), R2(in.g), N3(in.g), R3(in.g);
  AdvectionWork work(in.g);
  rhs_of(in, t, work, N, R);
  t.f_planes = {3, 5};
  rhs_of(in, t, work, N2, R2);
  EXPECT_EQ(R.u.data, R2.u.data);
  EXPECT_EQ(R.v.data, R2.v.data);
  EXPECT_EQ(R.w.data, R2.w.data);
  t.f_planes = {3, 4};
  rhs_of(in, t, work, N3, R3);
  EXPECT_GT(rel_diff(R3, R), 1e-6);
}
