#include "mlei/search/local_searches.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <nlopt.hpp>
#include <thread>

#include "mlei/core/error.hpp"

namespace mlei::search {

namespace {

// What one search and the calling thread share; every field is guarded by Exchange::mutex.
struct Search {
  Vector start;
  std::vector<LocalEvaluation> log;
  Vector request;  // the point it waits for
  bool asking = false;
  double reply = 0;
  bool done = false;
};

struct Exchange {
  std::mutex mutex;
  std::condition_variable changed;
  bool abort = false;  // the objective failed: every search must stop
};

struct Context {
  Search* search;
  Exchange* exchange;
};

// NLopt's objective in a search's thread: hand the point over, wait for its value. An abort is
// NLopt's forced stop (nlopt.hpp catches it in its own wrapper, so nothing unwinds through C).
double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto& [search, exchange] = *static_cast<Context*>(data);
  std::unique_lock lock(exchange->mutex);
  if (exchange->abort) throw nlopt::forced_stop();
  search->request = Eigen::Map<const Vector>(x, n);
  search->asking = true;
  exchange->changed.notify_all();
  exchange->changed.wait(lock, [&] { return !search->asking || exchange->abort; });
  if (exchange->abort) throw nlopt::forced_stop();
  search->log.push_back({search->request, search->reply});
  // NLopt needs finite values; -inf (EI exactly 0) becomes a very low finite value.
  return std::isfinite(search->reply) ? search->reply : -1e300;
}

// One NLopt search from `start` with `f` as its objective (NLopt's signature, `data` its context).
void optimize(LocalAlgorithm algorithm, int max_evaluations, const Vector& start, nlopt::func f, void* data) {
  const auto d = static_cast<unsigned>(start.size());
  nlopt::opt opt(algorithm == LocalAlgorithm::kBobyqa ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, d);
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  opt.set_max_objective(f, data);
  opt.set_maxeval(max_evaluations);
  opt.set_xtol_rel(1e-8);
  std::vector<double> x(start.data(), start.data() + d);
  for (double& v : x) v = std::clamp(v, 0.0, 1.0);
  double value = 0;
  opt.optimize(x, value);
}

void run_search(LocalAlgorithm algorithm, int max_evaluations, Search& search, Exchange& exchange) {
  try {
    Context context{&search, &exchange};
    optimize(algorithm, max_evaluations, search.start, objective, &context);
  } catch (...) {
    // Roundoff-limited, a forced stop, or NLopt out of memory: the log holds what was seen, and an
    // abort's cause is the calling thread's to report.
  }
  std::lock_guard lock(exchange.mutex);
  search.done = true;
  exchange.changed.notify_all();
}

// One after another: the objective is called directly, one point at a time. NLopt's C++ wrapper
// turns an exception of the objective into its own failure, so the exception is kept here, NLopt
// is stopped, and the exception comes out after.
struct InlineSearch {
  const std::function<Vector(const Matrix&)>* values;
  std::vector<LocalEvaluation> log;
  std::exception_ptr failure;
};

double inline_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;
  auto& search = *static_cast<InlineSearch*>(data);
  Matrix point = Eigen::Map<const Vector>(x, n);
  double value = 0;
  try {
    const Vector v = (*search.values)(point);
    require(v.size() == 1, "local search: the objective gave " + std::to_string(v.size()) + " values for 1 point");
    value = v[0];
  } catch (...) {
    search.failure = std::current_exception();
    throw nlopt::forced_stop();
  }
  search.log.push_back({point.col(0), value});
  return std::isfinite(value) ? value : -1e300;
}

std::vector<std::vector<LocalEvaluation>> one_after_another(LocalAlgorithm algorithm, const std::vector<Vector>& starts,
                                                            int max_evaluations,
                                                            const std::function<Vector(const Matrix&)>& values) {
  std::vector<std::vector<LocalEvaluation>> logs;
  for (const Vector& start : starts) {
    InlineSearch search{&values, {}, nullptr};
    try {
      optimize(algorithm, max_evaluations, start, inline_objective, &search);
    } catch (...) {  // as side by side: NLopt's own failures end only this search
    }
    if (search.failure) std::rethrow_exception(search.failure);
    logs.push_back(std::move(search.log));
  }
  return logs;
}

}  // namespace

std::vector<std::vector<LocalEvaluation>> maximize_from_starts(
    LocalAlgorithm algorithm, const std::vector<Vector>& starts, int max_evaluations,
    const std::function<Vector(const Matrix& points)>& values, LocalSchedule schedule) {
  require(max_evaluations > 0, "local search: the evaluation budget must be positive");
  if (schedule == LocalSchedule::kOneAfterAnother) return one_after_another(algorithm, starts, max_evaluations, values);
  std::vector<Search> searches(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) searches[i].start = starts[i];
  Exchange exchange;
  std::vector<std::thread> threads;
  auto stop_all = [&] {
    {
      std::lock_guard lock(exchange.mutex);
      exchange.abort = true;
    }
    exchange.changed.notify_all();
    for (std::thread& t : threads) t.join();
  };
  try {
    for (Search& s : searches)
      threads.emplace_back(run_search, algorithm, max_evaluations, std::ref(s), std::ref(exchange));
    for (;;) {
      std::vector<Search*> asking;
      {
        std::unique_lock lock(exchange.mutex);
        exchange.changed.wait(lock, [&] {
          return std::all_of(searches.begin(), searches.end(), [](const Search& s) { return s.asking || s.done; });
        });
        for (Search& s : searches)
          if (s.asking) asking.push_back(&s);
      }
      if (asking.empty()) break;  // every search has ended
      Matrix points(asking.front()->request.size(), static_cast<Eigen::Index>(asking.size()));
      for (std::size_t i = 0; i < asking.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = asking[i]->request;
      const Vector v = values(points);  // outside the lock: it may take long, and it may throw
      require(v.size() == points.cols(), "local search: the objective gave " + std::to_string(v.size()) +
                                             " values for " + std::to_string(points.cols()) + " points");
      {
        std::lock_guard lock(exchange.mutex);
        for (std::size_t i = 0; i < asking.size(); ++i) {
          asking[i]->reply = v[static_cast<Eigen::Index>(i)];
          asking[i]->asking = false;
        }
      }
      exchange.changed.notify_all();
    }
  } catch (...) {
    stop_all();
    throw;
  }
  for (std::thread& t : threads) t.join();
  std::vector<std::vector<LocalEvaluation>> logs;
  for (Search& s : searches) logs.push_back(std::move(s.log));
  return logs;
}

}  // namespace mlei::search
