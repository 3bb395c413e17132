// Algorithms a plan calls: constrained shortest paths, exact and heuristic tours, costs and
// checks. All of them respect the task's avoided rooms and directed moves.
#pragma once
#include <chrono>
#include <string>
#include <vector>

#include "nsp/runtime/graph.hpp"
#include "nsp/runtime/task.hpp"

namespace nsp {

// Solves any task kind the runtime knows (shortest_path, tour, visit_in_order) optimally when
// it can, else heuristically (tours beyond TourOptions::exact_room_limit). Throws no_path /
// no_tour when there is no answer, invalid_task for custom or malformed tasks.
Path solve(const Graph& graph, const Task& task);

// Cheapest path start -> goal avoiding task.avoid_rooms and task.avoid_moves (Dijkstra on the
// constraint-filtered directed view). Throws no_path.
Path shortest_path(const Graph& graph, const Task& task);
Path shortest_path(const Graph& graph, const std::string& start, const std::string& goal);

struct TourOptions {
  std::size_t exact_room_limit = 30;   // exact up to this many rooms, heuristic beyond
  std::chrono::milliseconds time_budget{2000};  // heuristic improvement budget
};

// Tours start and end at task.start and cover every room not in task.avoid_rooms, never
// taking a move in task.avoid_moves (directed). A house of one (non-avoided) room gives
// {start} with cost 0; two rooms give start -> other -> start through their door.
//   exactly_once:  cheapest Hamiltonian cycle of the constrained graph itself. Many houses
//                  have none (a room with one door, a tree, two blocks joined at one room):
//                  then no_tour ("no Hamiltonian cycle: ...").
//   at_least_once: cheapest closed walk = TSP over the metric closure of the constrained
//                  directed graph (asymmetric when moves are forbidden), expanded into real
//                  hops, so rooms may repeat in the path.
// Throws no_tour (start avoided, a room unreachable or without a way back, no Hamiltonian
// cycle), unknown_room, invalid_task (no start, or a goal other than the start).
// optimal_tour is always exact: Held-Karp up to 12 rooms, branch-and-bound with Lagrangian
// 1-tree bounds beyond (30 rooms at 40% density: ~20 ms median, ~100 ms p95 unconstrained on
// the development machine; see benchmarks/runtime-tours). Its time grows exponentially in
// the worst case, so for large houses use tour(), which switches to heuristic_tour beyond
// options.exact_room_limit rooms (counted without the avoided ones).
Path optimal_tour(const Graph& graph, const Task& task);
// Nearest-neighbour + 2-opt + Or-opt, then branch-and-bound improving it, until the budget
// ends (returns the optimum early if the search completes). The budget counts from when the
// metric closure (a Dijkstra per room) is built, and the construction gets at most a fifth of
// the local-search half, so large houses are improved too. Always a valid tour: for a sparse
// exactly_once house where no cycle is known at the deadline, the search continues until it
// finds one or proves there is none (no_tour).
Path heuristic_tour(const Graph& graph, const Task& task,
                    std::chrono::milliseconds budget = std::chrono::milliseconds{2000});
Path tour(const Graph& graph, const Task& task, const TourOptions& options = {});

// Total weight along the path; throws invalid_door for a hop without a door, unknown_room.
double path_cost(const Graph& graph, const Path& path);

enum class ViolationKind {
  empty_path,
  unknown_room,
  wrong_start,
  wrong_end,
  missing_door,       // consecutive rooms without a door
  avoided_room,       // enters a room the task avoids
  avoided_move,       // takes a directed move the task forbids
  not_closed,         // tour does not return to start
  room_not_visited,   // tour misses a room / visit_in_order misses a waypoint
  room_repeated,      // exactly_once tour enters a room twice
  waypoint_order,     // visit_in_order waypoints out of order
  wrong_cost          // path.cost differs from the real cost
};

struct Violation {
  ViolationKind kind;
  std::string message;  // e.g. "hop 3: Kitchen -> Garage has no door in create_graph()"
};

// Every way the path fails the task on this graph; empty means valid.
std::vector<Violation> check_path(const Graph& graph, const Task& task, const Path& path);

const char* to_string(ViolationKind kind);

}  // namespace nsp
