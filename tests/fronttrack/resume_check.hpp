#pragma once
// Shared check: a run stopped at t_split and resumed from its checkpoint writes the same
// diagnostics, bit for bit, as one uninterrupted run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/diagnostics_read.hpp"
#include "run.hpp"

inline void expect_resume_reproduces_run(const caps::Case& c, double t_split, const std::string& name,
                                         const std::vector<std::string>& series) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  ASSERT_EQ(caps::ft::run(c, {dir / "full", true, false, 1e9}), 0);
  caps::Case half = c;
  half.run.t_end = t_split;  // a sampling time, so both runs take the same steps
  ASSERT_EQ(caps::ft::run(half, {dir / "split", true, false, 1e9}), 0);
  ASSERT_EQ(caps::ft::run(c, {dir / "split", true, true, 1e9}), 0);
  const auto a = caps::read_diagnostics(dir / "full" / "diagnostics.h5");
  const auto b = caps::read_diagnostics(dir / "split" / "diagnostics.h5");
  ASSERT_EQ(a.samples(), b.samples());
  for (const auto& k : series)
    for (std::size_t i = 0; i < a.samples(); ++i)
      EXPECT_EQ(a.at(k)[i], b.at(k)[i]) << k << " row " << i;
  std::filesystem::remove_all(dir);
}
