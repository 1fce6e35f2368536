// Reading and writing the Nature 2015 map (13161 elites, 6-D, 36 genes) in each format, from and to
// memory, so the numbers are the parsers' and not the disk's.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "mlei/io/map_file.hpp"

namespace {

const mlei::qd::GridArchive& fixture() {
  static const mlei::qd::GridArchive a =
      mlei::io::load_map(std::string(MLEI_SOURCE_DIR) + "/../shared/fixtures/ite_nature2015_archive0.dat");
  return a;
}

std::string encoded(mlei::io::MapFormat f) {
  std::ostringstream out;
  if (f == mlei::io::MapFormat::kBinary) mlei::io::write_map_binary(out, fixture());
  else if (f == mlei::io::MapFormat::kText) mlei::io::write_map_text(out, fixture());
  else mlei::io::write_sferes_archive(out, fixture());
  return out.str();
}

void BM_Read(benchmark::State& state) {
  auto f = static_cast<mlei::io::MapFormat>(state.range(0));
  std::string bytes = encoded(f);
  for (auto _ : state) benchmark::DoNotOptimize(mlei::io::read_map(bytes, "bench", f).size());
  state.SetBytesProcessed(static_cast<long long>(state.iterations() * bytes.size()));
  state.SetLabel(mlei::io::to_string(f));
}

void BM_Write(benchmark::State& state) {
  auto f = static_cast<mlei::io::MapFormat>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(encoded(f).size());
  state.SetLabel(mlei::io::to_string(f));
}

}  // namespace

BENCHMARK(BM_Read)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Write)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
