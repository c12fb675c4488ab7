#pragma once
// Restarted GMRES(m) (Saad & Schultz 1986), matrix-free: the operator is a callback y = A x.
// Arnoldi with modified Gram–Schmidt, Givens rotations for the small least-squares problem;
// the residual is relative to ‖b‖ and checked on the true residual at each restart.
#include <functional>
#include <vector>

namespace caps::bem {

using LinearOperator = std::function<void(const std::vector<double>& x, std::vector<double>& y)>;

struct GmresOptions {
  int restart = 30;      // Krylov dimension m per cycle
  int max_iter = 300;    // operator applications in all cycles together
  double tol = 1e-8;     // stop when ‖b − A x‖ ≤ tol ‖b‖
};

struct GmresResult {
  int iterations = 0;    // operator applications inside Arnoldi (restart residuals not counted)
  double residual = 0;   // final ‖b − A x‖ / ‖b‖ (true residual)
  bool converged = false;
};

// x: on entry the initial guess (resized to b's size and zeroed if it does not match).
GmresResult gmres(const LinearOperator& A, const std::vector<double>& b, std::vector<double>& x,
                  const GmresOptions& opt = {});

}  // namespace caps::bem
