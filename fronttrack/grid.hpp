#pragma once
// Uniform staggered (MAC) grid of the front-tracking solver: periodic in x and z, no-slip walls
// at y = 0 (at rest) and y = L_y (moving at U in x). Cell (i, j, k) spans
// [i dx, (i+1) dx] × [j dy, (j+1) dy] × [k dz, (k+1) dz].
//   p, and any cell-centred scalar:   ((i+½)dx, (j+½)dy, (k+½)dz),  j = 0..ny−1
//   u (x-velocity) on x-faces:        (i dx,     (j+½)dy, (k+½)dz),  j = 0..ny−1
//   v (y-velocity) on y-faces:        ((i+½)dx,  j dy,     (k+½)dz),  j = 0..ny  (v = 0 at j = 0, ny)
//   w (z-velocity) on z-faces:        ((i+½)dx,  (j+½)dy, k dz),      j = 0..ny−1
// Storage: x fastest, then z, then y — index (j·nz + k)·nx + i — so that every y plane is one
// contiguous nz × nx block for the 2-D real FFTs, and a y line of one Fourier mode has stride
// nx·nz (v has ny + 1 planes).
#include <array>
#include <cstddef>
#include <vector>

namespace caps::ft {

struct Grid {
  int nx, ny, nz;
  double Lx, Ly, Lz;
  double dx() const { return Lx / nx; }
  double dy() const { return Ly / ny; }
  double dz() const { return Lz / nz; }
  std::size_t plane() const { return static_cast<std::size_t>(nx) * nz; }
  std::size_t cells() const { return plane() * ny; }
  // Index of (i, j, k) in a field with any number of y planes (periodic i, k must be in range).
  std::size_t at(int i, int j, int k) const {
    return (static_cast<std::size_t>(j) * nz + k) * nx + i;
  }
  // Same cell counts and box: the shape check of every field argument.
  bool operator==(const Grid&) const = default;
};

// Where a quantity lives on the MAC cell (the table above). In y only two positions occur: the
// y-faces (v, ny + 1 planes) and the cell centres (p, u, w and every other field, ny planes).
enum class Loc { Centre, XFace, YFace, ZFace };

// Number of y planes of a field at loc: ny + 1 (YFace) or ny.
inline int planes_of(const Grid& g, Loc loc) { return loc == Loc::YFace ? g.ny + 1 : g.ny; }

// A scalar field on ny (cell-centred in y) or ny + 1 (y-faces) planes.
struct Field {
  Grid g;
  int planes;  // ny or ny + 1
  std::vector<double> data;
  Field(const Grid& grid, int np) : g(grid), planes(np), data(grid.plane() * np, 0.0) {}
  // Whether this is a field of grid at loc: the shape check of every field argument.
  bool fits(const Grid& grid, Loc loc) const {
    return g == grid && planes == planes_of(grid, loc) &&
           data.size() == grid.plane() * static_cast<std::size_t>(planes);
  }
  double& operator()(int i, int j, int k) { return data[g.at(i, j, k)]; }
  double operator()(int i, int j, int k) const { return data[g.at(i, j, k)]; }
};

// A range of y planes [lo, hi] of a field, empty if hi < lo; every = all planes.
struct PlaneRange {
  int lo = 0, hi = -1;
  static constexpr PlaneRange every() { return {0, 1 << 30}; }
  bool contains(int j) const { return j >= lo && j <= hi; }
};

struct Velocity {
  Field u, v, w;
  explicit Velocity(const Grid& g) : u(g, g.ny), v(g, g.ny + 1), w(g, g.ny) {}
};

inline int wrap(int i, int n) { return ((i % n) + n) % n; }

// body(i, i − 1, i + 1) for i = 0..n−1 with periodic neighbours: the two ends apart, so that the
// interior loop has plain neighbours and vectorises (the operators' row loops). The body must
// write only what it alone reads at i (no value written at i is read at i ± 1 in the same row):
// the interior loop is declared free of loop-carried dependences, because with the many row
// pointers of the operators the compiler otherwise gives up its alias checks and stays scalar.
template <class F>
inline void for_each_periodic(int n, F&& body) {
  if (n == 1) {
    body(0, 0, 0);
    return;
  }
  body(0, n - 1, 1);
#pragma omp simd
  for (int i = 1; i < n - 1; ++i) body(i, i - 1, i + 1);
  body(n - 1, n - 2, 0);
}

}  // namespace caps::ft
