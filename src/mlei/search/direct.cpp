#include "mlei/search/direct.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <string>

#include "mlei/core/error.hpp"

namespace mlei::search {

namespace {

constexpr double kHuge = std::numeric_limits<double>::infinity();
// NLopt's constants, bit for bit: a third as a literal (multiplied, not divided by 3) and the
// tolerance under which two sides count as equally long.
constexpr double kThird = 0.3333333333333333333333;
constexpr double kEqualSide = 5e-2;

struct Rect {
  double size;  // half the longest side, rounded to float (so that sizes fall on a few exact values)
  double value;
  double age;  // creation order: the last tie-breaker
  Vector centre, widths;
};

// NLopt's order of rectangles: by size, then value, then age.
struct BySizeValueAge {
  bool operator()(const Rect* a, const Rect* b) const {
    if (a->size != b->size) return a->size < b->size;
    if (a->value != b->value) return a->value < b->value;
    return a->age < b->age;
  }
};

double rect_size(const Vector& widths) {
  double longest = 0;
  for (double w : widths) longest = std::max(longest, w);
  return static_cast<float>(longest * 0.5);
}

// Why the run ended early, if it did.
enum class Stop { kNone, kBudget, kXTolerance };

class DirectL {
 public:
  DirectL(int dim, const DirectOptions& o, const BatchFunction& f) : dim_(dim), options_(o), f_(f) {}

  std::vector<DirectEvaluation> run() {
    auto root = make_rect(Vector::Constant(dim_, 0.5), Vector::Ones(dim_), 0);
    root->value = evaluate(root->centre);  // the centre alone is evaluated without a stop check
    Rect* r = insert(std::move(root));
    if (divide(r) != Stop::kNone) return std::move(log_);
    while (divide_potentially_optimal() == Stop::kNone) {
    }
    return std::move(log_);
  }

 private:
  // ---- evaluations ---------------------------------------------------------------------------
  static std::string key(const Vector& x) {
    return std::string(reinterpret_cast<const char*>(x.data()), static_cast<std::size_t>(x.size()) * sizeof(double));
  }

  // Computes in one call of f the values of those `points` not known yet.
  void prefetch(const std::vector<Vector>& points) {
    std::vector<const Vector*> missing;
    std::set<std::string> queued;
    for (const Vector& x : points)
      if (!cache_.count(key(x)) && queued.insert(key(x)).second) missing.push_back(&x);
    if (missing.empty()) return;
    Matrix X(dim_, static_cast<Eigen::Index>(missing.size()));
    for (std::size_t i = 0; i < missing.size(); ++i) X.col(static_cast<Eigen::Index>(i)) = *missing[i];
    const Vector v = f_(X);
    require(v.size() == X.cols(), "DIRECT: the batch function gave " + std::to_string(v.size()) + " values for " +
                                      std::to_string(X.cols()) + " points");
    for (std::size_t i = 0; i < missing.size(); ++i) cache_.emplace(key(*missing[i]), v[static_cast<Eigen::Index>(i)]);
  }

  // One evaluation of the sequential algorithm, in its order.
  double evaluate(const Vector& x) {
    auto it = cache_.find(key(x));
    if (it == cache_.end()) {
      prefetch({x});
      it = cache_.find(key(x));
    }
    const double v = it->second;
    minimum_ = std::min(minimum_, v);
    log_.push_back({x, v});
    return v;
  }
  bool budget_spent() const { return static_cast<int>(log_.size()) >= options_.max_evaluations; }

  // ---- rectangles ----------------------------------------------------------------------------
  std::unique_ptr<Rect> make_rect(Vector centre, Vector widths, double value) {
    auto r = std::make_unique<Rect>();
    r->size = rect_size(widths);
    r->value = value;
    r->age = next_age_++;
    r->centre = std::move(centre);
    r->widths = std::move(widths);
    return r;
  }
  Rect* insert(std::unique_ptr<Rect> r) {
    Rect* raw = r.get();
    rects_.insert(raw);
    owned_.push_back(std::move(r));
    return raw;
  }

  bool is_longest(const Rect& r, int i) const {
    const double wmax = r.widths.maxCoeff();
    return wmax - r.widths[i] <= wmax * kEqualSide;
  }
  // The points dividing r evaluates: along each longest side, the centre moved by a third of it.
  std::vector<Vector> division_points(const Rect& r) const {
    std::vector<Vector> points;
    for (int i = 0; i < dim_; ++i) {
      if (!is_longest(r, i)) continue;
      for (const double sign : {-1.0, 1.0}) {
        Vector c = r.centre;
        c[i] = sign < 0 ? r.centre[i] - r.widths[i] * kThird : r.centre[i] + r.widths[i] * kThird;
        points.push_back(std::move(c));
      }
    }
    return points;
  }

  // Trisects every longest side of r: the outer thirds become new rectangles, r keeps the middle.
  Stop divide(Rect* r) {
    const std::vector<Vector> points = division_points(*r);
    prefetch(points);
    std::vector<double> values(2 * static_cast<std::size_t>(dim_), kHuge);
    std::vector<int> sides;
    std::size_t next = 0;
    for (int i = 0; i < dim_; ++i) {
      if (!is_longest(*r, i)) continue;
      sides.push_back(i);
      for (int k = 0; k < 2; ++k) {
        values[2 * static_cast<std::size_t>(i) + k] = evaluate(points[next++]);
        if (budget_spent()) return Stop::kBudget;
      }
    }
    // Sides in increasing order of their best value; a stable sort, as glibc's qsort_r (a merge
    // sort) leaves equal values in NLopt, so that ties keep the sides' order.
    std::vector<int> order(static_cast<std::size_t>(dim_));
    std::iota(order.begin(), order.end(), 0);
    auto best = [&](int i) { return std::min(values[2 * i], values[2 * i + 1]); };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return best(a) < best(b); });
    for (std::size_t s = 0; s < sides.size(); ++s) {
      const int i = order[s];
      rects_.erase(r);
      r->widths[i] *= kThird;
      r->size = rect_size(r->widths);
      r->age = next_age_++;
      rects_.insert(r);
      for (int k = 0; k < 2; ++k) {
        Vector c = r->centre;
        c[i] += r->widths[i] * (2 * k - 1);
        insert(make_rect(std::move(c), r->widths, values[2 * static_cast<std::size_t>(i) + k]));
      }
    }
    return Stop::kNone;
  }

  using Iter = std::set<Rect*, BySizeValueAge>::iterator;
  // The first rectangle of size above `size` (NLopt's find_gt with a value of -infinity).
  Iter first_above(double size) const {
    Rect probe{size, -kHuge, -kHuge, {}, {}};
    return rects_.upper_bound(&probe);
  }

  // The lower convex hull of the (size, value) points, one rectangle per point (NLopt's
  // convex_hull without duplicates, with its shortcuts and its quirk: the hull's second point is
  // never removed, since its search for an earlier distinct point stops at the first).
  std::vector<Rect*> lower_hull() const {
    std::vector<Rect*> hull;
    if (rects_.empty()) return hull;
    Iter n = rects_.begin();
    const double xmin = (*n)->size, yminmin = (*n)->value, xmax = (*rects_.rbegin())->size;
    hull.push_back(*n);
    if (xmin == xmax) return hull;
    const Iter nmax = first_above(xmax * (1 - 1e-13));
    const double ymaxmin = (*nmax)->value;
    const double minslope = (ymaxmin - yminmin) / (xmax - xmin);
    for (n = first_above(xmin * (1 + 1e-13)); n != nmax; ++n) {
      const Rect* k = *n;
      if (k->value > yminmin + (k->size - xmin) * minslope) continue;
      if (k->size == hull.back()->size) {
        // Above a point of the same size: skip the rest of this size (equal: a duplicate, not kept).
        if (k->value > hull.back()->value) n = std::prev(first_above(k->size * (1 + 1e-13)));
        continue;
      }
      while (hull.size() > 1) {
        const Rect* t1 = hull.back();
        const Rect* t2 = nullptr;
        int it2 = static_cast<int>(hull.size()) - 2;
        do {
          t2 = hull[static_cast<std::size_t>(it2--)];
        } while (it2 >= 0 && t2->size == t1->size && t2->value == t1->value);
        if (it2 < 0) break;
        // A left turn from t2 through t1 to k keeps t1.
        if ((t1->size - t2->size) * (k->value - t2->value) - (t1->value - t2->value) * (k->size - t2->size) >= 0) break;
        hull.pop_back();
      }
      hull.push_back(*n);
    }
    hull.push_back(*nmax);
    return hull;
  }

  // Whether hull[i] is potentially optimal: some slope makes it the lowest (with NLopt's
  // epsilon of 0), or it is the largest.
  bool potentially_optimal(const std::vector<Rect*>& hull, std::size_t i, std::size_t& after) const {
    std::size_t ip = i + 1;
    while (ip < hull.size() && hull[ip]->size == hull[i]->size) ++ip;
    long im = static_cast<long>(i) - 1;
    while (im >= 0 && hull[static_cast<std::size_t>(im)]->size == hull[i]->size) --im;
    double k1 = -kHuge, k2 = -kHuge;
    if (im >= 0)
      k1 = (hull[i]->value - hull[static_cast<std::size_t>(im)]->value) /
           (hull[i]->size - hull[static_cast<std::size_t>(im)]->size);
    if (ip < hull.size()) k2 = (hull[i]->value - hull[ip]->value) / (hull[i]->size - hull[ip]->size);
    const double k = k1 > k2 ? k1 : k2;
    after = ip;
    constexpr double kMagicEps = 0;  // NLopt's default for GN_DIRECT_L
    return hull[i]->value - k * hull[i]->size <= minimum_ - kMagicEps * std::fabs(minimum_) || ip == hull.size();
  }

  bool small(const Rect& r) const {
    for (double w : r.widths)
      if (w > 0 && w > options_.x_tolerance) return false;
    return true;
  }

  // One iteration: every potentially optimal rectangle divided.
  Stop divide_potentially_optimal() {
    const std::vector<Rect*> hull = lower_hull();
    // The points of every rectangle that is potentially optimal now, in one batch: a new minimum
    // found during the iteration can only remove rectangles from that set (it lowers the bar
    // they must pass), and a rectangle's points do not change until it is divided. Only as many
    // as the budget can still evaluate.
    {
      std::vector<Vector> batch;
      const int left = options_.max_evaluations - static_cast<int>(log_.size());
      const std::size_t room = static_cast<std::size_t>(std::max(0, left));
      for (std::size_t i = 0, after = 0; i < hull.size() && batch.size() < room; i = after)
        if (potentially_optimal(hull, i, after))
          for (Vector& x : division_points(*hull[i])) batch.push_back(std::move(x));
      if (batch.size() > room) batch.resize(room);
      prefetch(batch);
    }
    bool divided = false, x_tolerance = true;
    for (std::size_t i = 0, after = 0; i < hull.size(); i = after) {
      if (!potentially_optimal(hull, i, after)) continue;
      divided = true;
      if (const Stop s = divide(hull[i]); s != Stop::kNone) return s;
      x_tolerance = x_tolerance && small(*hull[i]);
    }
    if (!divided) {
      // None qualified (NLopt: "divide largest rectangle with smallest f"): the first of the
      // largest size.
      Iter largest = std::prev(rects_.end());
      while (largest != rects_.begin() && (*std::prev(largest))->size == (*largest)->size) --largest;
      return divide(*largest);
    }
    return x_tolerance ? Stop::kXTolerance : Stop::kNone;
  }

  int dim_;
  DirectOptions options_;
  const BatchFunction& f_;
  std::map<std::string, double> cache_;
  std::vector<DirectEvaluation> log_;
  double minimum_ = kHuge;
  double next_age_ = 0;
  std::set<Rect*, BySizeValueAge> rects_;
  std::vector<std::unique_ptr<Rect>> owned_;
};

}  // namespace

std::vector<DirectEvaluation> direct_l(int dim, const DirectOptions& options, const BatchFunction& f) {
  require(dim >= 1, "DIRECT: the dimension must be at least 1");
  require(options.max_evaluations >= 1, "DIRECT: the evaluation budget must be at least 1");
  return DirectL(dim, options, f).run();
}

}  // namespace mlei::search
