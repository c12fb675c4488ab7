// ft_fftw_wisdom: measures the FFTW plans of the plane transforms (plane_fft.hpp) at the shapes
// of kWisdomShapes and prints them as the C++ raw string of fronttrack/fftw_wisdom.inc:
//   build/fronttrack/ft_fftw_wisdom > fronttrack/fftw_wisdom.inc
// Run it on an idle machine; the result changes the solver's rounding, so the FT runs of the
// suites are rerun after a new one is committed.
#include <cstdio>

#include "plane_fft.hpp"

int main() {
  const std::string w = caps::ft::measure_plane_wisdom(caps::ft::kWisdomShapes);
  if (w.empty() || w.find(')') == std::string::npos) {
    std::fprintf(stderr, "ft_fftw_wisdom: FFTW exported no wisdom\n");
    return 1;
  }
  std::printf("R\"~~(%s)~~\"\n", w.c_str());
  return 0;
}
