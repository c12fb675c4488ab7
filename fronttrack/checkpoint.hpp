#pragma once
// Checkpoints of a front-tracking run (OUT/checkpoint.h5): the full state that the next step
// reads — velocity, pressure, the Adams–Bashforth history, front positions (λ ≠ 1: also the
// predicted front of the viscosity, front_solver.hpp), time and step — so
// that a resumed run reproduces an uninterrupted one exactly. Written to a temporary file and
// renamed, so a crash while writing keeps the previous checkpoint. The root attribute
// "checksum" (64-bit FNV-1a of every state entry) is checked on reading, which opens the file
// read-only.
#include <filesystem>

#include "front_solver.hpp"

namespace caps::ft {

void write_checkpoint(const std::filesystem::path& file, const FrontSolver& s, double next_sample,
                      double next_snapshot);
// Restores s (built from the same case); returns false when file does not exist. A file
// without a checksum or with a mismatching one throws CaseError (exit status 2).
bool read_checkpoint(const std::filesystem::path& file, FrontSolver& s, double& next_sample,
                     double& next_snapshot);

}  // namespace caps::ft
