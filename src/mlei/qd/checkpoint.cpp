#include "mlei/qd/checkpoint.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include "mlei/core/atomic_file.hpp"
#include "mlei/core/error.hpp"
#include "mlei/core/hash.hpp"
#include "mlei/qd/archive_codec.hpp"

namespace mlei::qd {
namespace {

constexpr char kMagic[8] = {'M', 'L', 'E', 'I', 'C', 'K', 'P', 'T'};

// Little-endian whatever the machine, so a checkpoint moves between hosts of a cluster.
class Writer {
 public:
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void str(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::size_t begin, std::size_t end, const std::string& source)
      : bytes_(bytes), pos_(begin), end_(end), source_(source) {}
  std::uint64_t u64() {
    need(8, "a number");
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
    pos_ += 8;
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string str(const char* what) {
    std::uint64_t n = u64();
    need(n, what);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool at_end() const { return pos_ == end_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(source_ + ": corrupt checkpoint at byte " + std::to_string(pos_) + ": " + why);
  }

 private:
  void need(std::uint64_t n, const char* what) {
    if (n > end_ - pos_) fail(std::string("truncated while reading ") + what);
  }
  const std::string& bytes_;
  std::size_t pos_, end_;
  const std::string& source_;
};

void write_options(Writer& w, const MapElitesOptions& o) {
  w.u64(o.initial);
  w.u64(o.batch);
  w.u64(static_cast<std::uint64_t>(o.variation.kind));
  w.f64(o.variation.rate);
  w.u64(static_cast<std::uint64_t>(o.variation.grid_steps));
  w.f64(o.variation.eta);
}

void write_doubles(Writer& w, const std::vector<double>& v) {
  w.u64(v.size());
  for (double x : v) w.f64(x);
}

std::vector<double> read_doubles(Reader& r, const char* what) {
  const std::uint64_t n = r.u64();
  if (n > (std::uint64_t{1} << 32)) r.fail(std::string("too many numbers in ") + what);
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 1u << 20)));
  for (std::uint64_t i = 0; i < n; ++i) v.push_back(r.f64());
  return v;
}

// Version 2: the emitters (as their JSON), the archive learning rate and threshold_min.
void write_emitter_options(Writer& w, const MapElitesOptions& o) {
  w.str(emitters_json(o.emitters));
  w.f64(o.archive_learning_rate);
  w.f64(o.threshold_min);
}

void read_emitter_options(Reader& r, MapElitesOptions& o, const std::string& source) {
  const std::string spec = r.str("the emitters");
  try {
    o.emitters = parse_emitters(spec, source + " (emitters)");
  } catch (const InputError& e) {
    r.fail(e.what());
  }
  o.archive_learning_rate = r.f64();
  o.threshold_min = r.f64();
}

MapElitesOptions read_options(Reader& r) {
  MapElitesOptions o;
  o.initial = r.u64();
  o.batch = r.u64();
  std::uint64_t kind = r.u64();
  if (kind > static_cast<std::uint64_t>(MutationKind::kPolynomial)) r.fail("unknown mutation kind");
  o.variation.kind = static_cast<MutationKind>(kind);
  o.variation.rate = r.f64();
  std::uint64_t steps = r.u64();
  if (steps > 1u << 30) r.fail("grid steps out of range");
  o.variation.grid_steps = static_cast<int>(steps);
  o.variation.eta = r.f64();
  return o;
}

void write_counters(Writer& w, const Counters& c) {
  for (std::uint64_t v : {c.evaluations, c.alive, c.dead, c.failed, c.added, c.improved}) w.u64(v);
  w.u64(c.failures.size());
  for (const auto& [message, count] : c.failures) {
    w.str(message);
    w.u64(count);
  }
}

Counters read_counters(Reader& r) {
  Counters c;
  for (std::uint64_t* v : {&c.evaluations, &c.alive, &c.dead, &c.failed, &c.added, &c.improved}) *v = r.u64();
  std::uint64_t n = r.u64();
  if (n > Counters::kMaxMessages + 1) r.fail("too many failure messages");
  for (std::uint64_t i = 0; i < n; ++i) {
    std::string message = r.str("a failure message");
    c.failures[message] = r.u64();
  }
  return c;
}

}  // namespace

std::string serialize_checkpoint(const Checkpoint& cp) {
  Writer w;
  const MapElites::State& s = cp.state;
  w.str(cp.task);
  w.u64(s.seed);
  w.u64(s.batches);
  write_options(w, s.options);
  write_counters(w, s.counters);
  w.u64(cp.budget);
  w.f64(cp.elapsed_seconds);
  w.str(encode_archive(s.archive));
  write_emitter_options(w, s.options);
  write_doubles(w, s.thresholds);
  w.u64(s.emitters.size());
  for (const std::vector<double>& e : s.emitters) write_doubles(w, e);

  std::string payload = std::move(w.bytes());
  Writer file;
  file.bytes().append(kMagic, sizeof kMagic);
  file.u64(kCheckpointVersion);
  file.u64(payload.size());
  file.bytes() += payload;
  file.u64(fnv1a(payload.data(), payload.size()));
  return std::move(file.bytes());
}

Checkpoint parse_checkpoint(const std::string& bytes, const std::string& source) {
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(source + ": not an mlei MAP-Elites checkpoint (bad magic)");
  Reader head(bytes, sizeof kMagic, bytes.size(), source);
  std::uint64_t version = head.u64();
  if (version < 1 || version > kCheckpointVersion)
    throw InputError(source + ": checkpoint version " + std::to_string(version) + ", this mlei reads versions 1 to " +
                     std::to_string(kCheckpointVersion));
  std::uint64_t size = head.u64();
  std::size_t begin = sizeof kMagic + 16;
  if (size > bytes.size() - begin || bytes.size() - begin - size != 8)
    throw InputError(source + ": checkpoint is truncated or has trailing bytes (" + std::to_string(bytes.size()) +
                     " bytes, the header announces " + std::to_string(size) + " of payload)");
  Reader tail(bytes, begin + size, bytes.size(), source);
  if (tail.u64() != fnv1a(bytes.data() + begin, size))
    throw InputError(source + ": checkpoint checksum mismatch (the file is corrupt)");

  Reader r(bytes, begin, begin + size, source);
  std::string task = r.str("the task");
  std::uint64_t seed = r.u64();
  std::uint64_t batches = r.u64();
  MapElitesOptions options = read_options(r);
  Counters counters = read_counters(r);
  std::uint64_t budget = r.u64();
  double elapsed = r.f64();
  const std::string archive = r.str("the archive");
  std::vector<double> thresholds;
  std::vector<std::vector<double>> emitters;
  if (version >= 2) {  // version 1: one mutation emitter, no thresholds (the defaults)
    read_emitter_options(r, options, source);
    thresholds = read_doubles(r, "the thresholds");
    const std::uint64_t n = r.u64();
    if (n > (1u << 20)) r.fail("too many emitters");
    for (std::uint64_t e = 0; e < n; ++e) emitters.push_back(read_doubles(r, "an emitter's state"));
  }
  if (!r.at_end()) r.fail("unexpected bytes after the emitters");
  GridArchive a = decode_archive(archive, source + " (archive)");
  try {
    options.validate();
  } catch (const InputError& e) {
    throw InputError(source + ": checkpoint holds invalid options: " + e.what());
  }
  MapElites::State state{std::move(a), options, seed, batches, std::move(counters), std::move(thresholds),
                         std::move(emitters)};
  try {
    MapElites check(state);  // the emitter states and thresholds fit the options
  } catch (const InputError& e) {
    throw InputError(source + ": checkpoint does not hold a consistent run: " + e.what());
  }
  return Checkpoint{std::move(state), std::move(task), budget, elapsed};
}

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint) {
  write_file_atomically(path, serialize_checkpoint(checkpoint));
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read checkpoint " + path.string());
  std::ostringstream content;
  content << in.rdbuf();
  return parse_checkpoint(content.str(), path.string());
}

void check_checkpoint_file(const std::filesystem::path& path, bool resume) {
  const bool exists = std::filesystem::exists(path);
  if (resume && !exists) throw InputError("checkpoint " + path.string() + " does not exist: there is no run to resume");
  if (!resume && exists)
    throw InputError("checkpoint " + path.string() +
                     " already exists: resume that run, or remove the file to start over");
}

void check_resumable(const Checkpoint& cp, const std::string& source, const std::string& task,
                     const MapElitesOptions& options, std::uint64_t seed, const CellLayout& shape, int genome_size) {
  const MapElites::State& s = cp.state;
  auto refuse = [&](const std::string& what) {
    throw InputError("cannot resume from " + source + ": " + what +
                     " (resume with the options of the original run, or start a new run)");
  };
  if (cp.task != task) refuse("it was made for task '" + cp.task + "', this run is '" + task + "'");
  if (s.seed != seed) refuse("it was made with seed " + std::to_string(s.seed) + ", not " + std::to_string(seed));
  const MapElitesOptions& o = s.options;
  if (o.initial != options.initial)
    refuse("it was made with an initial batch of " + std::to_string(o.initial) + ", not " +
           std::to_string(options.initial));
  if (o.batch != options.batch)
    refuse("it was made with batches of " + std::to_string(o.batch) + ", not " + std::to_string(options.batch));
  if (!(o.variation == options.variation)) refuse("it was made with other mutation options");
  if (!(o.emitters == options.emitters))
    refuse("it was made with the emitters " + emitters_json(o.emitters) + ", not " + emitters_json(options.emitters));
  if (o.archive_learning_rate != options.archive_learning_rate)
    refuse("it was made with the archive learning rate " + std::to_string(o.archive_learning_rate) + ", not " +
           std::to_string(options.archive_learning_rate));
  // threshold_min matters only where there are thresholds.
  if (o.archive_learning_rate < 1 && o.threshold_min != options.threshold_min)
    refuse("it was made with threshold_min " + std::to_string(o.threshold_min) + ", not " +
           std::to_string(options.threshold_min));
  if (!(s.archive.shape() == shape) || s.archive.genome_size() != genome_size)
    refuse("its archive has another grid or genome size than the task");
}

}  // namespace mlei::qd
