#include "io/provenance.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

#include "build_info.hpp"
#include "io/h5.hpp"
#include "version.hpp"

namespace caps {

namespace {

using Clock = std::chrono::system_clock;

// Taken during static initialisation, i.e. when the process starts.
const Clock::time_point kStart = Clock::now();
const std::chrono::steady_clock::time_point kSteadyStart = std::chrono::steady_clock::now();

std::string utc(Clock::time_point t) {
  const std::time_t s = Clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// The fields of the fixed-length stamp (build_info.hpp): "CAPS-PROVENANCE[" (16 characters),
// the commit (40), "|", the dirty flag (7), "]"; trailing blanks are padding.
static_assert(sizeof(build::provenance_stamp) == 16 + 40 + 1 + 7 + 1 + 1,
              "provenance stamp: fixed length (cmake/provenance.cmake)");
std::string stamp_field(std::size_t begin, std::size_t width) {
  std::string s(build::provenance_stamp + begin, width);
  s.erase(s.find_last_not_of(' ') + 1);
  return s;
}
std::string git_commit() { return stamp_field(16, 40); }
std::string git_dirty() { return stamp_field(57, 7); }

// Inside a parallel region (bemcapsule's held heights, one per thread) the team is the run's
// parallelism; outside it, the threads a parallel region would get.
int threads() { return omp_in_parallel() ? omp_get_num_threads() : omp_get_max_threads(); }

std::string short_build() {
  std::string commit = git_commit();
  if (commit.size() > 12) commit.resize(12);
  if (git_dirty() == "true") commit += " dirty";
  return "git " + commit + ", " + std::to_string(threads()) + " threads, " + host();
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> build_provenance() {
  return {{"version", kVersion},          {"git_commit", git_commit()},
          {"git_dirty", git_dirty()}, {"compiler", build::kCompiler},
          {"cxx_flags", build::kCxxFlags}, {"build_type", build::kBuildType}};
}

std::string version_text(const std::string& program) {
  std::string out = program + " " + kVersion + "\n";
  for (const auto& [key, value] : build_provenance())
    if (key != "version") out += "  " + key + ": " + value + "\n";
  return out;
}

double process_wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - kSteadyStart).count();
}

std::string utc_now() { return utc(Clock::now()); }

void ProvenanceStamp::begin(hid_t obj, const std::filesystem::path& file, bool resumed) {
  const auto first_start = resumed ? h5::read_string_attribute(obj, "start_time") : std::nullopt;
  if (first_start) {
    const std::string earlier = h5::read_string_attribute(obj, "resume_times").value_or("");
    h5::string_attribute(obj, "resume_times",
                         (earlier.empty() ? "" : earlier + "; ") + utc(kStart) + " (" +
                             short_build() + ")",
                         file);
    if (const auto w = h5::read_string_attribute(obj, "wall_seconds")) {
      try {
        wall_before_ = std::stod(*w);
      } catch (const std::exception&) {
        wall_before_ = 0.0;  // unreadable: count this segment only
      }
    }
    return;
  }
  for (const auto& [key, value] : build_provenance()) h5::string_attribute(obj, key, value, file);
  h5::string_attribute(obj, "omp_threads", std::to_string(threads()), file);
  h5::string_attribute(obj, "host", host(), file);
  h5::string_attribute(obj, "start_time", utc(kStart), file);
}

void ProvenanceStamp::end(hid_t obj, const std::filesystem::path& file) const {
  h5::string_attribute(obj, "end_time", utc_now(), file);
  h5::string_attribute(obj, "wall_seconds", seconds_text(wall_before_ + process_wall_seconds()),
                       file);
}

}  // namespace caps
