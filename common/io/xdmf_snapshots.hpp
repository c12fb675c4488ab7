#pragma once
// Membrane snapshots for ParaView: DIR/snapshots.h5 holds /step_NNNNNN/{x [n,3], tri [m,3] int,
// nodal fields} with attribute "time"; DIR/snapshots.xdmf (XDMF 3, temporal collection) is
// rewritten after every step so it is complete whenever the run stops.
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "types.hpp"

namespace caps {

class SnapshotWriter {
 public:
  // name -> n values (scalar) or 3n values (vector, node-major) per node
  using NodalFields = std::vector<std::pair<std::string, std::vector<double>>>;

  // Creates DIR if missing. With resume = true existing steps are kept and numbering goes on.
  explicit SnapshotWriter(const std::filesystem::path& dir, bool resume = false);
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  // Field names: letters, digits, '_' or '-', not "x" or "tri".
  void write(double t, const Points& x, const std::vector<Triangle>& tri,
             const NodalFields& fields = {});
  void truncate_after(double t);  // for resume: drop steps later than t
  std::size_t steps() const { return steps_.size(); }
  std::filesystem::path h5_path() const { return dir_ / "snapshots.h5"; }
  std::filesystem::path xdmf_path() const { return dir_ / "snapshots.xdmf"; }

 private:
  struct Field {
    std::string name;
    int components;  // 1 or 3
  };
  struct Step {
    int index;
    double t;
    std::size_t nodes, triangles;
    std::vector<Field> fields;
  };
  void scan_existing();
  void write_xdmf() const;

  std::filesystem::path dir_;
  hid_t file_ = -1;
  std::vector<Step> steps_;
};

}  // namespace caps
