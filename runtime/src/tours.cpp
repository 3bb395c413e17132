// Tours: closed walks from task.start back to it through every room the task does not avoid,
// never entering an avoided room nor taking a forbidden directed move.
//   exactly_once  = cheapest Hamiltonian cycle of the constrained graph itself;
//   at_least_once = cheapest closed walk = asymmetric TSP over the metric closure of the
//                   constrained *directed* graph (a forbidden move X->Y makes d(X,Y) != d(Y,X)),
//                   expanded back into real hops.
// The search itself (Held-Karp, branch-and-bound, local search) lives in tour_solver.cpp.
#include <algorithm>
#include <chrono>
#include <deque>

#include "constraints.hpp"
#include "nsp/runtime/algorithms.hpp"
#include "tour_solver.hpp"

namespace nsp {
namespace {

using detail::CostMatrix;
using detail::kInfinity;

// The rooms a tour must cover, as a dense directed instance. rooms[0] is the start.
struct TourInstance {
  std::vector<std::size_t> rooms;  // graph vertices
  CostMatrix door;                 // door[i][j]: weight of an allowed move rooms[i] -> rooms[j]
  CostMatrix leg;                  // what the solver sees: door (exactly_once) or closure
  std::vector<std::vector<std::size_t>> next_hop;  // at_least_once: first hop of leg i -> j
};

std::vector<bool> reachable(const CostMatrix& m, bool reverse) {
  const std::size_t n = m.size();
  std::vector<bool> seen(n, false);
  std::deque<std::size_t> queue{0};
  seen[0] = true;
  while (!queue.empty()) {
    const std::size_t u = queue.front();
    queue.pop_front();
    for (std::size_t v = 0; v < n; ++v)
      if (!seen[v] && (reverse ? m[v][u] : m[u][v]) < kInfinity) seen[v] = true, queue.push_back(v);
  }
  return seen;
}

// Validates the task and builds the instance; throws invalid_task, unknown_room, no_tour.
TourInstance prepare(const Graph& graph, const Task& task) {
  if (task.start.empty())
    throw invalid_task("the tour has no start room: use Task::tour(\"<room>\", Visit::...)");
  const std::size_t start = graph.vertex(task.start);  // unknown_room with suggestions
  if (!task.goal.empty() && task.goal != task.start)
    throw invalid_task("a tour ends where it starts, but the task's goal '" + task.goal +
                       "' differs from its start '" + task.start + "'");
  const detail::Constraints c(graph, task);  // unknown_room for avoided names
  if (c.avoided[start])
    throw no_tour("the start room " + task.start + " is itself avoided, so no tour can begin there");

  TourInstance t;
  t.rooms.push_back(start);
  for (std::size_t v = 0; v < c.n; ++v)
    if (v != start && !c.avoided[v]) t.rooms.push_back(v);
  const std::size_t m = t.rooms.size();
  std::vector<std::size_t> index(c.n, m);
  for (std::size_t i = 0; i < m; ++i) index[t.rooms[i]] = i;

  t.door.assign(m, std::vector<double>(m, kInfinity));
  const auto& g = graph.bgl();
  for (std::size_t i = 0; i < m; ++i)
    for (auto [it, end] = boost::out_edges(t.rooms[i], g); it != end; ++it) {
      const std::size_t v = boost::target(*it, g);
      if (index[v] < m && c.move_allowed(t.rooms[i], v))
        t.door[i][index[v]] = boost::get(boost::edge_weight, g, *it);
    }

  const auto there = reachable(t.door, false), back = reachable(t.door, true);
  for (std::size_t i = 1; i < m; ++i) {
    const std::string& r = graph.name(t.rooms[i]);
    if (!there[i])
      throw no_tour("no tour: room " + r + " cannot be reached from " + task.start +
                    " without entering an avoided room or taking a forbidden move");
    if (!back[i])
      throw no_tour("no tour: from room " + r + " there is no way back to " + task.start +
                    " without entering an avoided room or taking a forbidden move");
  }

  if (task.visit == Visit::exactly_once) {
    // A room entered and left exactly once needs two different usable neighbours.
    for (std::size_t i = 0; m >= 3 && i < m; ++i) {
      std::vector<std::size_t> around;
      for (std::size_t j = 0; j < m; ++j)
        if (t.door[i][j] < kInfinity || t.door[j][i] < kInfinity) around.push_back(j);
      if (around.size() < 2)
        throw no_tour("no Hamiltonian cycle: room " + graph.name(t.rooms[i]) +
                      " has only one usable door (to " + graph.name(t.rooms[around[0]]) +
                      "), so no tour can enter and leave it while visiting every room exactly "
                      "once");
    }
    t.leg = t.door;
    return t;
  }

  // Floyd-Warshall on the constrained directed moves; next_hop rebuilds each leg.
  t.leg = t.door;
  t.next_hop.assign(m, std::vector<std::size_t>(m, m));
  for (std::size_t i = 0; i < m; ++i) {
    t.leg[i][i] = 0;
    for (std::size_t j = 0; j < m; ++j)
      if (t.door[i][j] < kInfinity) t.next_hop[i][j] = j;
  }
  for (std::size_t k = 0; k < m; ++k)
    for (std::size_t i = 0; i < m; ++i) {
      if (t.leg[i][k] == kInfinity) continue;
      for (std::size_t j = 0; j < m; ++j)
        if (t.leg[i][k] + t.leg[k][j] < t.leg[i][j]) {
          t.leg[i][j] = t.leg[i][k] + t.leg[k][j];
          t.next_hop[i][j] = t.next_hop[i][k];
        }
    }
  return t;
}

// Expands a solver order into rooms; the cost is summed hop by hop in path order, exactly as
// path_cost() does, so check_path() agrees bit for bit.
Path to_path(const Graph& graph, const TourInstance& t, const std::vector<std::size_t>& order) {
  std::vector<std::size_t> hops{0};
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::size_t to = order[(i + 1) % order.size()];
    if (t.next_hop.empty()) {
      hops.push_back(to);
      continue;
    }
    for (std::size_t at = order[i]; at != to;) {
      at = t.next_hop[at][to];
      hops.push_back(at);
    }
  }
  Path p;
  double cost = 0;
  for (std::size_t i = 0; i < hops.size(); ++i) {
    p.rooms.push_back(graph.name(t.rooms[hops[i]]));
    if (i) cost += t.door[hops[i - 1]][hops[i]];
  }
  p.cost = cost;
  return p;
}

[[noreturn]] void throw_no_cycle(const Task& task) {
  throw no_tour("no Hamiltonian cycle: no tour from " + task.start +
                " enters every room exactly once under the constraints (the doors do not allow "
                "it; a tour that may pass rooms again is Visit::at_least_once)");
}

Path single_room(const Task& task) { return Path({task.start}, 0.0); }

}  // namespace

Path optimal_tour(const Graph& graph, const Task& task) {
  const TourInstance t = prepare(graph, task);
  if (t.rooms.size() == 1) return single_room(task);
  const auto found = detail::exact_tour(t.leg);
  if (found.order.empty()) throw_no_cycle(task);
  return to_path(graph, t, found.order);
}

Path heuristic_tour(const Graph& graph, const Task& task, std::chrono::milliseconds budget) {
  // The budget is for improving the tour: it starts once the instance (the metric closure, a
  // Dijkstra per room) is built. At 1000 rooms the closure alone took longer than half of a
  // 200 ms budget, and no 2-opt step ever ran.
  const TourInstance t = prepare(graph, task);
  const auto begin = detail::Clock::now();
  if (t.rooms.size() == 1) return single_room(task);
  // Half the budget to construct + improve locally, the rest to let branch-and-bound improve
  // on it (it may even finish and prove optimality). For exactly_once a sparse house may
  // defeat the local search; the search then continues past the deadline until it finds the
  // first Hamiltonian cycle or proves there is none, because a wrong answer is worse than a
  // late one.
  const auto seed = detail::local_search_tour(t.leg, begin + budget / 2);
  const auto found = detail::branch_and_bound_tour(t.leg, seed, begin + budget);
  if (found.order.empty()) throw_no_cycle(task);
  return to_path(graph, t, found.order);
}

Path tour(const Graph& graph, const Task& task, const TourOptions& options) {
  const detail::Constraints c(graph, task);
  const auto rooms = static_cast<std::size_t>(std::count(c.avoided.begin(), c.avoided.end(), false));
  if (rooms <= options.exact_room_limit) return optimal_tour(graph, task);
  return heuristic_tour(graph, task, options.time_budget);
}

}  // namespace nsp
