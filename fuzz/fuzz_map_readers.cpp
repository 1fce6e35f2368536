// libFuzzer target over every map reader (scripts/fuzz.sh builds and runs it). Each input is fed
// to the binary, text and Sferes readers and to the dispatching read_map. A reader may only
// accept the input or throw mlei::InputError; anything else (a crash, a sanitizer report, another
// exception, a leak) is a bug. An accepted map must survive a write/read round trip unchanged.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>

#include "mlei/core/error.hpp"
#include "mlei/io/map_file.hpp"

namespace {

using mlei::io::MapFormat;
using mlei::io::MapReadOptions;
using mlei::qd::GridArchive;

void check_round_trip(const GridArchive& a, MapFormat format, const MapReadOptions& options) {
  std::ostringstream out;
  if (format == MapFormat::kBinary) mlei::io::write_map_binary(out, a);
  else if (format == MapFormat::kText) mlei::io::write_map_text(out, a);
  else if (format == MapFormat::kPyribsCsv) mlei::io::write_pyribs_csv(out, a);
  else mlei::io::write_sferes_archive(out, a);
  if (format == MapFormat::kSferes && a.empty()) return;  // an empty Sferes file is (rightly) an error
  // Written Sferes lines are "descriptor reward genome" (the layout the CVT read may have detected
  // otherwise): they read back with descriptor-first defaults, the reward after the descriptor.
  MapReadOptions back = options;
  if (format == MapFormat::kSferes && a.shape().is_cvt()) {
    back.archive.descriptor_dims = a.dims();
    back.archive.reward_column = a.dims() + 1;
  }
  GridArchive b = mlei::io::read_map(out.str(), "round-trip", format, back);
  if (format == MapFormat::kSferes) {
    // The Sferes file keeps no shape: compare what it keeps.
    if (b.size() != a.size()) std::abort();
    return;
  }
  if (!(a == b)) std::abort();
}

void read_with(std::string_view data, MapFormat format, const MapReadOptions& options) {
  try {
    std::istringstream in{std::string(data)};
    GridArchive a = format == MapFormat::kBinary ? mlei::io::read_map_binary(in, "fuzz", options)
                    : format == MapFormat::kText ? mlei::io::read_map_text(in, "fuzz", options)
                    : format == MapFormat::kPyribsCsv ? mlei::io::read_pyribs_csv(in, "fuzz", options)
                                                      : mlei::io::read_sferes_archive(in, "fuzz", options);
    check_round_trip(a, format, options);
  } catch (const mlei::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  MapReadOptions options;
  options.max_cells = 1u << 16;  // keeps every accepted grid small enough for the fuzzer's memory limit
  read_with(bytes, MapFormat::kBinary, options);
  read_with(bytes, MapFormat::kText, options);
  read_with(bytes, MapFormat::kSferes, options);
  read_with(bytes, MapFormat::kPyribsCsv, options);
  MapReadOptions given = options;
  given.archive.descriptor_dims = 2;
  given.archive.binning = mlei::qd::Binning::kFloor;
  read_with(bytes, MapFormat::kSferes, given);
  // A CVT archive (pymap_elites or Sferes2 lines, pyribs CSV) on three 2-D centroids, and the
  // centroids reader itself.
  MapReadOptions cvt = options;
  cvt.archive.centroids = mlei::Matrix(2, 3);
  cvt.archive.centroids << 0.2, 0.8, 0.5, 0.3, 0.25, 0.9;
  read_with(bytes, MapFormat::kSferes, cvt);
  read_with(bytes, MapFormat::kPyribsCsv, cvt);
  try {
    std::istringstream in{std::string(bytes)};
    mlei::io::read_centroids(in, "fuzz");
  } catch (const mlei::InputError&) {
  }
  try {
    mlei::io::read_map(bytes, "fuzz", std::nullopt, options);
  } catch (const mlei::InputError&) {
  }
  return 0;
}
