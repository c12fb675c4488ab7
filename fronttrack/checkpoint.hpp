#pragma once
// Checkpoints of a front-tracking run (OUT/checkpoint.h5): the full state that the next step
// reads — velocity, pressure, the Adams–Bashforth history, front positions, time and step — so
// that a resumed run reproduces an uninterrupted one exactly. Written to a temporary file and
// renamed, so a crash while writing keeps the previous checkpoint.
#include <filesystem>

#include "front_solver.hpp"

namespace caps::ft {

void write_checkpoint(const std::filesystem::path& file, const FrontSolver& s, double next_sample,
                      double next_snapshot);
// Restores s (built from the same case); returns false when file does not exist.
bool read_checkpoint(const std::filesystem::path& file, FrontSolver& s, double& next_sample,
                     double& next_snapshot);

}  // namespace caps::ft
