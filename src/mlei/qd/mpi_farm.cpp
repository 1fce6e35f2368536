#include "mlei/qd/mpi_farm.hpp"

#include <mpi.h>

#include <cstring>
#include <string>

#include "mlei/core/error.hpp"
#include "mlei/qd/local_evaluation.hpp"

namespace mlei::qd::mpi {
namespace {

enum Tag : int { kWork = 1, kResult = 2, kStop = 3 };

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw Error(std::string("MPI: ") + what + " failed (code " + std::to_string(code) + ")");
}

// Results travel as raw bytes: the ranks of one run are the same build on the same kind of host.
class Packer {
 public:
  template <class T>
  void put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof v);
  }
  void put_doubles(const double* data, std::size_t n) {
    put(static_cast<std::uint64_t>(n));
    const char* p = reinterpret_cast<const char*>(data);
    bytes_.insert(bytes_.end(), p, p + n * sizeof(double));
  }
  std::vector<char>& bytes() { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class Unpacker {
 public:
  explicit Unpacker(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  void get_doubles(double* out, std::size_t n) {
    need(n * sizeof(double));
    std::memcpy(out, bytes_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
  }

 private:
  void need(std::size_t n) const {
    if (n > bytes_.size() - pos_) throw Error("MPI: truncated result message");
  }
  const std::vector<char>& bytes_;
  std::size_t pos_ = 0;
};

std::vector<char> pack_results(std::uint64_t first, const std::vector<EvaluationResult>& results) {
  Packer p;
  p.put(first);
  p.put(static_cast<std::uint64_t>(results.size()));
  for (const EvaluationResult& r : results) {
    p.put(r.reward);
    p.put(static_cast<std::uint8_t>(r.alive));
    p.put_doubles(r.descriptor.data(), static_cast<std::size_t>(r.descriptor.size()));
    p.put(static_cast<std::uint64_t>(r.error.size()));
    p.bytes().insert(p.bytes().end(), r.error.begin(), r.error.end());
  }
  return std::move(p.bytes());
}

// Stores the results of one message at their batch positions.
std::size_t unpack_results(const std::vector<char>& bytes, std::vector<EvaluationResult>& into) {
  Unpacker u(bytes);
  auto first = u.get<std::uint64_t>();
  auto count = u.get<std::uint64_t>();
  if (first > into.size() || count > into.size() - first) throw Error("MPI: result message out of range");
  for (std::uint64_t i = 0; i < count; ++i) {
    EvaluationResult& r = into[first + i];
    r.reward = u.get<double>();
    r.alive = u.get<std::uint8_t>() != 0;
    auto dims = u.get<std::uint64_t>();
    if (dims > bytes.size()) throw Error("MPI: corrupt result message");
    r.descriptor.resize(static_cast<Eigen::Index>(dims));
    u.get_doubles(r.descriptor.data(), dims);
    auto length = u.get<std::uint64_t>();
    if (length > bytes.size()) throw Error("MPI: corrupt result message");
    r.error.resize(length);
    for (auto& c : r.error) c = u.get<char>();
  }
  return count;
}

// Work message: [first index, count, genome size, genes...] as doubles.
void send_work(const std::vector<Vector>& genomes, std::size_t first, std::size_t count, int worker) {
  std::size_t dim = static_cast<std::size_t>(genomes[first].size());
  std::vector<double> buffer{static_cast<double>(first), static_cast<double>(count), static_cast<double>(dim)};
  buffer.reserve(3 + count * dim);
  for (std::size_t i = first; i < first + count; ++i)
    buffer.insert(buffer.end(), genomes[i].data(), genomes[i].data() + dim);
  check(MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_DOUBLE, worker, kWork, MPI_COMM_WORLD),
        "sending work");
}

}  // namespace

Session::Session() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) throw Error("MPI: already initialised; create one mpi::Session per process");
  check(MPI_Init(nullptr, nullptr), "MPI_Init");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

Farm::Farm(const Session& session, Evaluator local_fallback, FarmOptions options)
    : local_(std::move(local_fallback)), options_(options), workers_(session.size() - 1) {
  if (session.rank() != 0) throw Error("MPI: the farm runs on rank 0; other ranks call serve()");
}

Farm::~Farm() {
  try {
    release();
  } catch (...) {
    // A destructor must not throw; MPI_Finalize will report a broken communicator.
  }
}

void Farm::release() {
  if (released_) return;
  released_ = true;
  for (int w = 1; w <= workers_; ++w) check(MPI_Send(nullptr, 0, MPI_DOUBLE, w, kStop, MPI_COMM_WORLD), "releasing workers");
}

std::vector<EvaluationResult> Farm::operator()(const std::vector<Vector>& genomes) {
  if (released_) throw Error("MPI: the farm was released");
  const std::size_t n = genomes.size();
  if (workers_ == 0) return evaluate_batch(genomes, local_, options_.local_threads);
  std::vector<EvaluationResult> results(n);
  std::size_t chunk = options_.chunk;
  if (chunk == 0) chunk = std::max<std::size_t>(1, (n + 4 * workers_ - 1) / (4 * static_cast<std::size_t>(workers_)));
  std::size_t next = 0;
  int busy = 0;
  auto hand_out = [&](int worker) {
    if (next >= n) return;
    std::size_t count = std::min(chunk, n - next);
    send_work(genomes, next, count, worker);
    next += count;
    ++busy;
  };
  for (int w = 1; w <= workers_; ++w) hand_out(w);
  std::vector<char> buffer;
  while (busy > 0) {
    MPI_Status status;
    check(MPI_Probe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &status), "waiting for results");
    int size = 0;
    MPI_Get_count(&status, MPI_BYTE, &size);
    buffer.resize(static_cast<std::size_t>(size));
    check(MPI_Recv(buffer.data(), size, MPI_BYTE, status.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "receiving results");
    unpack_results(buffer, results);
    --busy;
    hand_out(status.MPI_SOURCE);
  }
  return results;
}

void serve(const Evaluator& evaluate, int threads) {
  std::vector<double> buffer;
  for (;;) {
    MPI_Status status;
    check(MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "waiting for work");
    int size = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &size);
    buffer.resize(static_cast<std::size_t>(size));
    check(MPI_Recv(buffer.data(), size, MPI_DOUBLE, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "receiving work");
    if (status.MPI_TAG == kStop) return;
    if (size < 3) throw Error("MPI: malformed work message");
    auto first = static_cast<std::uint64_t>(buffer[0]);
    auto count = static_cast<std::size_t>(buffer[1]);
    auto dim = static_cast<Eigen::Index>(buffer[2]);
    if (static_cast<std::size_t>(size) != 3 + count * static_cast<std::size_t>(dim))
      throw Error("MPI: malformed work message");
    std::vector<Vector> genomes(count);
    for (std::size_t i = 0; i < count; ++i)
      genomes[i] = Eigen::Map<const Vector>(buffer.data() + 3 + i * static_cast<std::size_t>(dim), dim);
    std::vector<char> reply = pack_results(first, evaluate_batch(genomes, evaluate, threads));
    check(MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD),
          "sending results");
  }
}

}  // namespace mlei::qd::mpi
