#pragma once
// The force a membrane or drop interface exerts on the fluid at each node,
// F_node = −∂E/∂x_node (physics notes, "Sign of the membrane load"); the traction jump of the
// paper's (2.2) is f dA = −F_node.
#include <memory>

#include "mesh/surface_mesh.hpp"

namespace caps {

class InterfaceForce {
 public:
  virtual ~InterfaceForce() = default;
  virtual double energy(const Points& x) const = 0;
  // F is resized to x.size(). Threads: OpenMP; the result does not depend on the thread count.
  virtual void forces(const Points& x, Points& F) const = 0;
};

}  // namespace caps
