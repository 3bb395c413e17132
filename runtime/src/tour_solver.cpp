// Tour search on a directed cost matrix: Held-Karp DP, Lagrangian branch-and-bound, and a
// 2-opt/Or-opt local search. See tour_solver.hpp for the contract of each.
#include "tour_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace nsp::detail {

double cyclic_cost(const CostMatrix& c, const std::vector<std::size_t>& order) {
  if (order.empty()) return kInfinity;
  double total = 0;
  for (std::size_t i = 0; i < order.size(); ++i)
    total += c[order[i]][order[(i + 1) % order.size()]];
  return order.size() == 1 ? 0.0 : total;
}

namespace {

// Relative tolerance for "this bound reaches the incumbent": floating-point sums of the same
// edges in different orders differ in the last bits, and a bound must not prune the optimum.
double tolerance(double value) { return 1e-9 * std::max(1.0, std::abs(value)); }

bool deadline_passed(const std::optional<Clock::time_point>& deadline) {
  return deadline && Clock::now() >= *deadline;
}

}  // namespace

TourSearchResult held_karp_tour(const CostMatrix& c) {
  const std::size_t n = c.size();
  TourSearchResult out;
  if (n == 0) return out;
  if (n == 1) {
    out.order = {0};
    out.cost = 0;
    return out;
  }
  // Bit j of a mask stands for vertex j + 1 (vertex 0 is the fixed start).
  const std::size_t k = n - 1;
  const std::size_t masks = std::size_t{1} << k;
  std::vector<double> dp(masks * k, kInfinity);
  std::vector<std::uint8_t> parent(masks * k, 0xff);
  for (std::size_t j = 0; j < k; ++j) dp[(std::size_t{1} << j) * k + j] = c[0][j + 1];
  for (std::size_t mask = 1; mask < masks; ++mask) {
    for (std::size_t j = 0; j < k; ++j) {
      if (!(mask >> j & 1)) continue;
      const double here = dp[mask * k + j];
      if (here == kInfinity) continue;
      const auto& row = c[j + 1];
      for (std::size_t t = 0; t < k; ++t) {
        if (mask >> t & 1) continue;
        const double w = row[t + 1];
        if (w == kInfinity) continue;
        const std::size_t next = mask | (std::size_t{1} << t);
        double& slot = dp[next * k + t];
        if (here + w < slot) {
          slot = here + w;
          parent[next * k + t] = static_cast<std::uint8_t>(j);
        }
      }
    }
  }
  const std::size_t full = masks - 1;
  std::size_t last = k;
  for (std::size_t j = 0; j < k; ++j) {
    const double total = dp[full * k + j] + c[j + 1][0];
    if (total < out.cost) {
      out.cost = total;
      last = j;
    }
  }
  if (last == k) {
    out.cost = kInfinity;
    return out;
  }
  std::vector<std::size_t> rev;
  std::size_t mask = full;
  for (std::size_t j = last; j != 0xff;) {
    rev.push_back(j + 1);
    const std::size_t p = parent[mask * k + j];
    mask &= ~(std::size_t{1} << j);
    j = mask ? p : 0xff;
  }
  out.order.push_back(0);
  out.order.insert(out.order.end(), rev.rbegin(), rev.rend());
  // Recompute in tour order so the cost is exactly the sum a caller would compute.
  out.cost = cyclic_cost(c, out.order);
  return out;
}

namespace {

// Depth-first branch-and-bound over tour prefixes 0 -> ... -> u. The remaining problem is a
// Hamiltonian path u -> (all unvisited U) -> 0. Relaxation: a spanning tree of U (on the
// symmetric costs min(c_ij, c_ji), which never exceed the directed ones) plus one directed move
// u -> x and one y -> 0 with x != y; the Lagrangian penalties pi (degree 2 in U) tighten it.
class BranchAndBound {
 public:
  BranchAndBound(const CostMatrix& c, std::optional<Clock::time_point> deadline)
      : c_(c), n_(c.size()), deadline_(deadline), sym_(n_, std::vector<double>(n_, kInfinity)) {
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < n_; ++j)
        if (i != j) sym_[i][j] = std::min(c_[i][j], c_[j][i]);
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < n_; ++j)
        if (i != j && c_[i][j] < kInfinity) sum += c_[i][j], ++count;
    mean_edge_ = count ? std::max(sum / static_cast<double>(count), 1e-6) : 1.0;
  }

  TourSearchResult run(const std::vector<std::size_t>& initial) {
    if (initial.size() == n_) {
      const double cost = cyclic_cost(c_, initial);
      if (cost < kInfinity) {
        best_cost_ = cost;
        best_ = initial;
      }
    }
    prefix_ = {0};
    visited_.assign(n_, false);
    visited_[0] = true;
    search(0.0, std::vector<double>(n_, 0.0), /*root=*/true);
    TourSearchResult out;
    out.exhaustive = !aborted_;
    if (!best_.empty()) {
      out.order = best_;
      out.cost = cyclic_cost(c_, best_);
    }
    return out;
  }

 private:
  struct Bound {
    bool feasible = false;  // false: the subtree holds no tour
    bool solved = false;    // true: the subtree's optimum was found and recorded
    double value = kInfinity;
  };

  void offer(const std::vector<std::size_t>& tour, double cost) {
    if (cost < best_cost_) {
      best_cost_ = cost;
      best_ = tour;
    }
  }

  bool prune(double lower) const {
    return best_cost_ < kInfinity && lower >= best_cost_ - tolerance(best_cost_);
  }

  // Cheap necessary conditions: each unvisited vertex needs a way in (from u or another
  // unvisited vertex) and a way out (to another unvisited vertex or to 0); at most one of them
  // may depend on u alone for entry, and at most one on 0 alone for exit.
  bool degrees_possible(std::size_t u, const std::vector<std::size_t>& rest) const {
    int only_from_u = 0, only_to_start = 0;
    for (std::size_t x : rest) {
      bool in_rest = false, out_rest = false;
      for (std::size_t y : rest) {
        if (y == x) continue;
        in_rest = in_rest || c_[y][x] < kInfinity;
        out_rest = out_rest || c_[x][y] < kInfinity;
        if (in_rest && out_rest) break;
      }
      const bool in_u = c_[u][x] < kInfinity, out_0 = c_[x][0] < kInfinity;
      if (!in_rest && !in_u) return false;
      if (!out_rest && !out_0) return false;
      if (!in_rest && ++only_from_u > 1) return false;
      if (!out_rest && ++only_to_start > 1) return false;
    }
    return true;
  }

  // Lagrangian bound of the subproblem at the current prefix; improves `pi` in place.
  Bound bound(double prefix_cost, std::size_t u, const std::vector<std::size_t>& rest,
              std::vector<double>& pi, int iterations) {
    Bound b;
    const std::size_t k = rest.size();
    std::vector<double> key(k);
    std::vector<std::size_t> tree_parent(k);
    std::vector<char> in_tree(k);
    std::vector<int> degree(k);
    std::vector<double> best_pi = pi;
    double lambda = 2.0;
    int since_improved = 0;
    for (int it = 0; it < iterations; ++it) {
      if (deadline_passed(deadline_) && !best_.empty()) {
        aborted_ = true;
        return b;
      }
      // Prim on the penalised symmetric costs of U, O(k^2): dense matrices make this the
      // right choice over a heap.
      double tree = 0;
      std::fill(key.begin(), key.end(), kInfinity);
      std::fill(in_tree.begin(), in_tree.end(), 0);
      std::fill(degree.begin(), degree.end(), 0);
      key[0] = 0;
      tree_parent[0] = k;
      for (std::size_t step = 0; step < k; ++step) {
        std::size_t pick = k;
        for (std::size_t i = 0; i < k; ++i)
          if (!in_tree[i] && (pick == k || key[i] < key[pick])) pick = i;
        if (key[pick] == kInfinity) return b;  // U is disconnected: no Hamiltonian path
        in_tree[pick] = 1;
        tree += key[pick];
        if (tree_parent[pick] != k) ++degree[pick], ++degree[tree_parent[pick]];
        const auto& row = sym_[rest[pick]];
        for (std::size_t i = 0; i < k; ++i) {
          if (in_tree[i]) continue;
          const double w = row[rest[i]] + pi[rest[pick]] + pi[rest[i]];
          if (w < key[i]) key[i] = w, tree_parent[i] = pick;
        }
      }
      // Cheapest u -> x and y -> 0 with x != y (k >= 2 here).
      std::size_t x1 = k, x2 = k, y1 = k, y2 = k;
      auto enter = [&](std::size_t i) { return c_[u][rest[i]] + pi[rest[i]]; };
      auto leave = [&](std::size_t i) { return c_[rest[i]][0] + pi[rest[i]]; };
      for (std::size_t i = 0; i < k; ++i) {
        if (x1 == k || enter(i) < enter(x1)) x2 = x1, x1 = i;
        else if (x2 == k || enter(i) < enter(x2)) x2 = i;
        if (y1 == k || leave(i) < leave(y1)) y2 = y1, y1 = i;
        else if (y2 == k || leave(i) < leave(y2)) y2 = i;
      }
      std::size_t ex = x1, ly = y1;
      if (x1 == y1) {
        if (enter(x1) + leave(y2) <= enter(x2) + leave(y1)) ly = y2;
        else ex = x2;
      }
      const double ends = enter(ex) + leave(ly);
      if (ends == kInfinity) return b;
      double pi_sum = 0;
      for (std::size_t i = 0; i < k; ++i) pi_sum += pi[rest[i]];
      const double value = prefix_cost + tree + ends - 2 * pi_sum;
      b.feasible = true;
      // Every pi gives a valid bound, so the node keeps the best one seen.
      if (b.value == kInfinity || value > b.value + tolerance(value)) {
        b.value = value;
        best_pi = pi;
        since_improved = 0;
      } else {
        ++since_improved;
      }
      if (prune(b.value)) break;
      ++degree[ex];
      ++degree[ly];
      double norm = 0;
      for (std::size_t i = 0; i < k; ++i) norm += double(degree[i] - 2) * double(degree[i] - 2);
      if (norm == 0) {
        // Every vertex of U has degree 2: the relaxation is a Hamiltonian path u -> ex ... ly
        // -> 0. If its directed cost equals the bound, it is this subtree's optimum.
        std::vector<std::size_t> tour = prefix_;
        std::vector<char> seen(k, 0);
        std::size_t at = ex, from = k;
        double cost = prefix_cost + c_[u][rest[ex]];
        for (std::size_t step = 0; step < k; ++step) {
          tour.push_back(rest[at]);
          seen[at] = 1;
          std::size_t next = k;
          for (std::size_t i = 0; i < k && next == k; ++i)
            if (!seen[i] && i != from && (tree_parent[i] == at || tree_parent[at] == i)) next = i;
          if (next == k) break;
          cost += c_[rest[at]][rest[next]];
          from = at;
          at = next;
        }
        if (tour.size() == n_) {
          cost += c_[rest[at]][0];
          // (A missing directed move makes cost infinite: then the relaxation's path is only
          // usable the other way round, or not at all, and the node must still branch.)
          if (cost < kInfinity) offer(tour, cost);
          if (cost < kInfinity && cost <= b.value + tolerance(cost)) {
            b.solved = true;
            break;
          }
        }
        break;  // the subgradient is zero: no further progress possible at this node
      }
      if (since_improved >= 5) lambda /= 2, since_improved = 0;
      const double target = best_cost_ < kInfinity ? best_cost_ : value + mean_edge_;
      const double step = lambda * std::max(target - value, 1e-3 * mean_edge_) / norm;
      for (std::size_t i = 0; i < k; ++i) pi[rest[i]] += step * double(degree[i] - 2);
    }
    pi = best_pi;
    return b;
  }

  void search(double prefix_cost, std::vector<double> pi, bool root) {
    if (aborted_) return;
    if (deadline_passed(deadline_) && !best_.empty()) {
      aborted_ = true;
      return;
    }
    const std::size_t u = prefix_.back();
    std::vector<std::size_t> rest;
    for (std::size_t v = 0; v < n_; ++v)
      if (!visited_[v]) rest.push_back(v);
    if (rest.size() <= 1) {
      std::vector<std::size_t> tour = prefix_;
      double cost = prefix_cost;
      if (rest.empty()) {
        cost += c_[u][0];
      } else {
        cost += c_[u][rest[0]] + c_[rest[0]][0];
        tour.push_back(rest[0]);
      }
      if (cost < kInfinity) offer(tour, cost);
      return;
    }
    if (!degrees_possible(u, rest)) return;
    // The root converges the penalties once; children inherit them and only adjust. Measured
    // on 30-room closures: 15 child iterations beat 8 (weaker bounds, more nodes) and 40-100
    // (more time per node). Separate in/out penalties (a directed bound) were also tried and
    // converged too slowly to pay off.
    const Bound b = bound(prefix_cost, u, rest, pi, root ? 400 : 15);
    if (aborted_ || !b.feasible || b.solved || prune(b.value)) return;
    // Most promising child first: cheapest penalised move out of u finds good tours early.
    std::vector<std::pair<double, std::size_t>> children;
    for (std::size_t x : rest)
      if (c_[u][x] < kInfinity) children.emplace_back(c_[u][x] + pi[x], x);
    std::sort(children.begin(), children.end());
    for (const auto& [key, x] : children) {
      if (prune(b.value)) return;  // the incumbent improved while searching a sibling
      prefix_.push_back(x);
      visited_[x] = true;
      search(prefix_cost + c_[u][x], pi, false);
      visited_[x] = false;
      prefix_.pop_back();
      if (aborted_) return;
    }
  }

  const CostMatrix& c_;
  std::size_t n_;
  std::optional<Clock::time_point> deadline_;
  CostMatrix sym_;
  double mean_edge_ = 1.0;
  std::vector<std::size_t> prefix_;
  std::vector<bool> visited_;
  std::vector<std::size_t> best_;
  double best_cost_ = kInfinity;
  bool aborted_ = false;
};

}  // namespace

TourSearchResult branch_and_bound_tour(const CostMatrix& c,
                                       const std::vector<std::size_t>& initial,
                                       std::optional<Clock::time_point> deadline) {
  if (c.size() <= 3) return held_karp_tour(c);  // nothing to bound
  return BranchAndBound(c, deadline).run(initial);
}

namespace {

// Local search on a finite copy of the matrix: a missing move costs more than any tour made of
// real moves, so improving moves remove missing ones first.
class LocalSearch {
 public:
  LocalSearch(const CostMatrix& c, std::optional<Clock::time_point> deadline)
      : n_(c.size()), deadline_(deadline), w_(c) {
    double max_finite = 0;
    for (const auto& row : c)
      for (double x : row)
        if (x < kInfinity) max_finite = std::max(max_finite, x);
    const double missing = (max_finite + 1) * static_cast<double>(n_ + 1);
    for (auto& row : w_)
      for (double& x : row)
        if (x == kInfinity) x = missing;
  }

  std::vector<std::size_t> run() {
    std::vector<std::size_t> best = construct();
    improve(best);
    return best;
  }

 private:
  double cost(const std::vector<std::size_t>& t) const {
    double total = 0;
    for (std::size_t i = 0; i < n_; ++i) total += w_[t[i]][t[(i + 1) % n_]];
    return total;
  }

  // Nearest neighbour from every start vertex, rotated so the tour begins at 0. Each start
  // costs O(n^2), all of them O(n^3): with a deadline, construction gets a fifth of the time
  // left, so 2-opt and Or-opt still run (at 1000 rooms, trying every start used the whole
  // budget and the tour came back as plain nearest neighbour).
  std::vector<std::size_t> construct() const {
    std::optional<Clock::time_point> until;
    if (deadline_) {
      const auto now = Clock::now();
      until = *deadline_ > now ? now + (*deadline_ - now) / 5 : now;
    }
    std::vector<std::size_t> best;
    double best_cost = kInfinity;
    for (std::size_t first = 0; first < n_; ++first) {
      if (first > 0 && deadline_passed(until)) break;
      std::vector<std::size_t> t{first};
      std::vector<char> used(n_, 0);
      used[first] = 1;
      for (std::size_t step = 1; step < n_; ++step) {
        std::size_t pick = n_;
        for (std::size_t v = 0; v < n_; ++v)
          if (!used[v] && (pick == n_ || w_[t.back()][v] < w_[t.back()][pick])) pick = v;
        used[pick] = 1;
        t.push_back(pick);
      }
      std::rotate(t.begin(), std::find(t.begin(), t.end(), std::size_t{0}), t.end());
      const double cst = cost(t);
      if (cst < best_cost) best_cost = cst, best = std::move(t);
    }
    return best;
  }

  void improve(std::vector<std::size_t>& t) const {
    bool changed = true;
    while (changed && !deadline_passed(deadline_)) {
      changed = two_opt(t) || or_opt(t);
    }
  }

  // Reverse t[i+1..j]; with asymmetric costs the reversed inner edges are priced from prefix
  // sums of forward and backward costs.
  bool two_opt(std::vector<std::size_t>& t) const {
    if (n_ < 4) return false;
    std::vector<double> fwd(n_, 0), bwd(n_, 0);
    for (std::size_t i = 1; i < n_; ++i) {
      fwd[i] = fwd[i - 1] + w_[t[i - 1]][t[i]];
      bwd[i] = bwd[i - 1] + w_[t[i]][t[i - 1]];
    }
    for (std::size_t i = 0; i + 2 < n_; ++i) {
      for (std::size_t j = i + 2; j < n_; ++j) {
        const std::size_t a = t[i], b = t[i + 1], d = t[j], e = t[(j + 1) % n_];
        const double before = w_[a][b] + (fwd[j] - fwd[i + 1]) + w_[d][e];
        const double after = w_[a][d] + (bwd[j] - bwd[i + 1]) + w_[b][e];
        if (after < before - tolerance(before)) {
          std::reverse(t.begin() + static_cast<std::ptrdiff_t>(i + 1),
                       t.begin() + static_cast<std::ptrdiff_t>(j + 1));
          return true;
        }
      }
    }
    return false;
  }

  // Move a segment of 1..3 rooms (not containing position 0) between two other neighbours.
  bool or_opt(std::vector<std::size_t>& t) const {
    if (n_ < 4) return false;
    for (std::size_t len = 1; len <= 3; ++len) {
      for (std::size_t i = 1; i + len <= n_; ++i) {
        const std::size_t s0 = t[i], s1 = t[i + len - 1];
        const std::size_t p = t[i - 1], q = t[(i + len) % n_];
        const double removed = w_[p][s0] + w_[s1][q] - w_[p][q];
        for (std::size_t k = 0; k < n_; ++k) {
          if (k + 1 >= i && k < i + len) continue;  // edge touching the segment
          const std::size_t x = t[k], y = t[(k + 1) % n_];
          const double added = w_[x][s0] + w_[s1][y] - w_[x][y];
          if (added < removed - tolerance(removed)) {
            std::vector<std::size_t> seg(t.begin() + static_cast<std::ptrdiff_t>(i),
                                         t.begin() + static_cast<std::ptrdiff_t>(i + len));
            t.erase(t.begin() + static_cast<std::ptrdiff_t>(i),
                    t.begin() + static_cast<std::ptrdiff_t>(i + len));
            const auto at = std::find(t.begin(), t.end(), x) + 1;
            t.insert(at, seg.begin(), seg.end());
            return true;
          }
        }
      }
    }
    return false;
  }

  std::size_t n_;
  std::optional<Clock::time_point> deadline_;
  CostMatrix w_;
};

}  // namespace

std::vector<std::size_t> local_search_tour(const CostMatrix& c,
                                           std::optional<Clock::time_point> deadline) {
  if (c.empty()) return {};
  if (c.size() == 1) return {0};
  return LocalSearch(c, deadline).run();
}

TourSearchResult exact_tour(const CostMatrix& c) {
  // Measured (benchmarks/runtime-tours): at 14 rooms Held-Karp takes ~2-4 ms while
  // branch-and-bound needs well under 1 ms at 18; below ~12 the DP is instant and has no
  // worst case, so it keeps the small sizes.
  if (c.size() <= 12) return held_karp_tour(c);
  return branch_and_bound_tour(c, local_search_tour(c));
}

}  // namespace nsp::detail
