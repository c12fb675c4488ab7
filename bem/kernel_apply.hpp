#pragma once
// The single layer's hot loop: Green's functions applied to a force vector, written out
// component-wise so that the compiler vectorises the loop over source nodes. The matrix forms
// in green_free.hpp / green_blake.hpp are the readable reference; a test checks they agree.
// Normalisation u_i = G_ij q_j / (8πμ) (physics notes).
#include <cmath>

namespace caps::bem {

// Free-space Stokeslet S(r)·q = q/r + r (r·q)/r³ with r = x − y.
inline void stokeslet_apply(double rx, double ry, double rz, double qx, double qy, double qz,
                            double& ux, double& uy, double& uz) {
  const double r2 = rx * rx + ry * ry + rz * rz;
  const double ir = 1.0 / std::sqrt(r2), ir3 = ir * ir * ir;
  const double rq = (rx * qx + ry * qy + rz * qz) * ir3;
  ux += qx * ir + rx * rq;
  uy += qy * ir + ry * rq;
  uz += qz * ir + rz * rq;
}

// S(r)·q and S(r)·m for two vectors with one square root and one division (the single layer
// applies the Stokeslet to the load and to the subtraction normal at the same pair).
inline void stokeslet_apply2(double rx, double ry, double rz, double qx, double qy, double qz,
                             double mx, double my, double mz, double& ux, double& uy, double& uz,
                             double& vx, double& vy, double& vz) {
  const double r2 = rx * rx + ry * ry + rz * rz;
  const double ir = 1.0 / std::sqrt(r2), ir3 = ir * ir * ir;
  const double rq = (rx * qx + ry * qy + rz * qz) * ir3, rm = (rx * mx + ry * my + rz * mz) * ir3;
  ux += qx * ir + rx * rq;
  uy += qy * ir + ry * rq;
  uz += qz * ir + rz * rq;
  vx += mx * ir + rx * rm;
  vy += my * ir + ry * rm;
  vz += mz * ir + rz * rm;
}

// Blake's image system (wall y = 0) for a pole at y = (y₁, h, y₃), field x: G − S(x − y).
//   −S(X)·q + 2h [ −x₂ D(X)·q̃ + (ê₂ (X·q̃) − X q̃₂)/R³ ],  X = x − (y₁, −h, y₃),
// with q̃ = (q₁, −q₂, q₃) (the ε_j of the notes) and D(X)·v = v/R³ − 3X (X·v)/R⁵.
inline void blake_image_apply(double x1, double x2, double x3, double y1, double h, double y3,
                              double qx, double qy, double qz, double& ux, double& uy, double& uz) {
  const double X1 = x1 - y1, X2 = x2 + h, X3 = x3 - y3;
  const double R2 = X1 * X1 + X2 * X2 + X3 * X3;
  const double iR = 1.0 / std::sqrt(R2), iR3 = iR * iR * iR, iR5 = iR3 * iR * iR;
  const double Xq = X1 * qx + X2 * qy + X3 * qz;
  const double Xqt = X1 * qx - X2 * qy + X3 * qz;  // X·q̃
  const double a = -x2 * iR3, b = 3.0 * x2 * Xqt * iR5;
  const double c = 2.0 * h;
  ux += -(qx * iR + X1 * Xq * iR3) + c * (a * qx + X1 * b - X1 * (-qy) * iR3);
  uy += -(qy * iR + X2 * Xq * iR3) + c * (a * (-qy) + X2 * b + Xqt * iR3 - X2 * (-qy) * iR3);
  uz += -(qz * iR + X3 * Xq * iR3) + c * (a * qz + X3 * b - X3 * (-qy) * iR3);
}

}  // namespace caps::bem
