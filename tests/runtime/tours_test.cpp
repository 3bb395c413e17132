// Tours (both semantics) against brute force: permutations for exactly_once, a Dijkstra over
// (room, visited set) states for at_least_once. Neither shares code with the runtime.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <set>

#include "random_houses.hpp"

namespace {

using nsp::testing::add_random_constraints;
using nsp::testing::random_house;

bool move_ok(const nsp::Graph& g, const nsp::Task& t, const std::string& a, const std::string& b) {
  if (!g.has_door(a, b)) return false;
  for (const auto& r : t.avoid_rooms)
    if (r == b) return false;
  for (const auto& m : t.avoid_moves)
    if (m.from == a && m.to == b) return false;
  return true;
}

std::vector<std::string> rooms_to_cover(const nsp::Graph& g, const nsp::Task& t) {
  std::vector<std::string> out;
  for (const auto& r : g.rooms())
    if (std::find(t.avoid_rooms.begin(), t.avoid_rooms.end(), r) == t.avoid_rooms.end())
      out.push_back(r);
  return out;
}

// Cheapest Hamiltonian cycle by trying every order of the other rooms.
std::optional<double> brute_exactly_once(const nsp::Graph& g, const nsp::Task& t) {
  auto rooms = rooms_to_cover(g, t);
  rooms.erase(std::find(rooms.begin(), rooms.end(), t.start));
  if (rooms.empty()) return 0.0;
  std::sort(rooms.begin(), rooms.end());
  std::optional<double> best;
  do {
    double cost = 0;
    std::string at = t.start;
    bool ok = true;
    for (std::size_t i = 0; i <= rooms.size() && ok; ++i) {
      const std::string& to = i < rooms.size() ? rooms[i] : t.start;
      if (!move_ok(g, t, at, to)) ok = false;
      else cost += g.weight(at, to), at = to;
    }
    if (ok && (!best || cost < *best)) best = cost;
  } while (std::next_permutation(rooms.begin(), rooms.end()));
  return best;
}

// Cheapest closed walk through every room: Dijkstra over (room, set of rooms seen).
std::optional<double> brute_at_least_once(const nsp::Graph& g, const nsp::Task& t) {
  const auto rooms = rooms_to_cover(g, t);
  std::map<std::string, unsigned> bit;
  for (std::size_t i = 0; i < rooms.size(); ++i) bit[rooms[i]] = 1u << i;
  const unsigned full = (1u << rooms.size()) - 1;
  using State = std::pair<std::string, unsigned>;
  std::map<State, double> dist;
  using Item = std::pair<double, State>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  const State first{t.start, bit[t.start]};
  dist[first] = 0;
  pq.push({0, first});
  while (!pq.empty()) {
    auto [d, s] = pq.top();
    pq.pop();
    if (d > dist[s]) continue;
    if (s.first == t.start && s.second == full) return d;
    for (const auto& nb : g.neighbors(s.first)) {
      if (!move_ok(g, t, s.first, nb)) continue;
      const State n{nb, s.second | bit[nb]};
      const double nd = d + g.weight(s.first, nb);
      auto it = dist.find(n);
      if (it == dist.end() || nd < it->second) dist[n] = nd, pq.push({nd, n});
    }
  }
  return std::nullopt;
}

void expect_matches_brute_force(const nsp::Graph& g, const nsp::Task& t) {
  const auto want = t.visit == nsp::Visit::exactly_once ? brute_exactly_once(g, t)
                                                        : brute_at_least_once(g, t);
  if (!want) {
    CHECK_THROWS_AS(nsp::optimal_tour(g, t), nsp::no_tour);
    return;
  }
  const nsp::Path p = nsp::optimal_tour(g, t);
  const auto violations = nsp::check_path(g, t, p);
  for (const auto& v : violations) INFO(v.message);
  CHECK(violations.empty());
  REQUIRE(p.cost.has_value());
  CHECK(*p.cost == doctest::Approx(*want).epsilon(1e-12));
  CHECK(nsp::path_cost(g, p) == doctest::Approx(*want).epsilon(1e-12));
}

}  // namespace

TEST_CASE("optimal tours equal brute force on hundreds of random constrained houses") {
  std::mt19937 rng(20240611);
  int feasible[2] = {0, 0}, infeasible[2] = {0, 0};
  for (int round = 0; round < 600; ++round) {
    const std::size_t n = 1 + round % 9;
    const double density = std::uniform_real_distribution<double>(0.3, 1.0)(rng);
    const auto h = random_house(rng, n, density, round % 5 == 0);
    const auto visit = round % 2 ? nsp::Visit::at_least_once : nsp::Visit::exactly_once;
    const std::string start = h.names[std::uniform_int_distribution<std::size_t>(0, n - 1)(rng)];
    nsp::Task t = nsp::Task::tour(start, visit);
    add_random_constraints(rng, h, t, n > 3 ? 2 : 0, 3, start);
    CAPTURE(round);
    CAPTURE(n);
    expect_matches_brute_force(h.graph, t);
    const bool ok = (visit == nsp::Visit::exactly_once ? brute_exactly_once(h.graph, t)
                                                       : brute_at_least_once(h.graph, t))
                        .has_value();
    (ok ? feasible : infeasible)[round % 2]++;
  }
  // The sample must exercise both outcomes of both semantics, or it proves little.
  CHECK(feasible[0] > 50);
  CHECK(feasible[1] > 50);
  CHECK(infeasible[0] > 20);
  CHECK(infeasible[1] > 5);
}

TEST_CASE("tour() uses the exact solver up to exact_room_limit and a valid heuristic beyond") {
  std::mt19937 rng(7);
  for (int round = 0; round < 40; ++round) {
    const std::size_t n = 6 + round % 4;
    const auto h = random_house(rng, n, 0.7, false);
    const auto visit = round % 2 ? nsp::Visit::at_least_once : nsp::Visit::exactly_once;
    nsp::Task t = nsp::Task::tour("Room1", visit);
    add_random_constraints(rng, h, t, 1, 2, "Room1");
    CAPTURE(round);
    const auto want = visit == nsp::Visit::exactly_once ? brute_exactly_once(h.graph, t)
                                                        : brute_at_least_once(h.graph, t);
    nsp::TourOptions heuristic;
    heuristic.exact_room_limit = 2;
    heuristic.time_budget = std::chrono::milliseconds{20};
    if (!want) {
      CHECK_THROWS_AS(nsp::tour(h.graph, t), nsp::no_tour);
      CHECK_THROWS_AS(nsp::tour(h.graph, t, heuristic), nsp::no_tour);
      continue;
    }
    CHECK(*nsp::tour(h.graph, t).cost == doctest::Approx(*want));
    const nsp::Path p = nsp::tour(h.graph, t, heuristic);
    CHECK(nsp::check_path(h.graph, t, p).empty());
    CHECK(*p.cost >= *want - 1e-9);
  }
}

TEST_CASE("at_least_once respects directed forbidden moves: the closure is asymmetric") {
  // A - B - C in a line plus a long door A - C. Forbidding B -> A forces the way back from B
  // through C, so the best walk is A -> B -> C -> A (cost 1 + 1 + 10), not A -> B -> C -> B -> A.
  nsp::Graph g{"A", "B", "C"};
  g.add_door("A", "B", 1).add_door("B", "C", 1).add_door("A", "C", 10);
  nsp::Task t = nsp::Task::tour("A", nsp::Visit::at_least_once);
  CHECK(*nsp::optimal_tour(g, t).cost == 4);
  t.avoid_move("B", "A");
  const nsp::Path p = nsp::optimal_tour(g, t);
  CHECK(p.rooms == std::vector<std::string>{"A", "B", "C", "A"});
  CHECK(*p.cost == 12);
}

TEST_CASE("at_least_once expands closure legs into real hops through already-seen rooms") {
  // A star: every tour must come back through the hub.
  nsp::Graph g{"Hub", "X", "Y", "Z"};
  g.add_door("Hub", "X", 1).add_door("Hub", "Y", 2).add_door("Hub", "Z", 3);
  const nsp::Task t = nsp::Task::tour("X", nsp::Visit::at_least_once);
  const nsp::Path p = nsp::optimal_tour(g, t);
  CHECK(p.rooms.front() == "X");
  CHECK(p.rooms.back() == "X");
  CHECK(p.size() == 7);
  CHECK(*p.cost == 12);
  CHECK(nsp::check_path(g, t, p).empty());
  CHECK_THROWS_WITH_AS(nsp::optimal_tour(g, nsp::Task::tour("X")),
                       doctest::Contains("no Hamiltonian cycle: room X has only one usable door"),
                       nsp::no_tour);
}

TEST_CASE("a one-room tour is the start alone with cost 0") {
  nsp::Graph g{"Hall", "Attic"};
  g.add_door("Hall", "Attic", 4);
  for (auto visit : {nsp::Visit::exactly_once, nsp::Visit::at_least_once}) {
    nsp::Task t = nsp::Task::tour("Hall", visit).avoid_room("Attic");
    const nsp::Path p = nsp::optimal_tour(g, t);
    CHECK(p.rooms == std::vector<std::string>{"Hall"});
    CHECK(*p.cost == 0);
    CHECK(nsp::check_path(g, t, p).empty());
  }
}

TEST_CASE("a two-room tour goes there and back through the one door") {
  nsp::Graph g{"Hall", "Attic"};
  g.add_door("Hall", "Attic", 4);
  const nsp::Path p = nsp::optimal_tour(g, nsp::Task::tour("Hall"));
  CHECK(p.rooms == std::vector<std::string>{"Hall", "Attic", "Hall"});
  CHECK(*p.cost == 8);
  CHECK_THROWS_AS(nsp::optimal_tour(g, nsp::Task::tour("Hall").avoid_move("Attic", "Hall")),
                  nsp::no_tour);
}

TEST_CASE("impossible tours throw no_tour naming the reason") {
  nsp::Graph g{"A", "B", "C", "D"};
  g.add_door("A", "B").add_door("B", "C").add_door("C", "D").add_door("D", "A");
  SUBCASE("the start room is avoided") {
    CHECK_THROWS_WITH_AS(nsp::optimal_tour(g, nsp::Task::tour("A").avoid_room("A")),
                         doctest::Contains("start room A is itself avoided"), nsp::no_tour);
  }
  SUBCASE("a room cannot be reached") {
    const auto t = nsp::Task::tour("A", nsp::Visit::at_least_once).avoid_room("B").avoid_room("D");
    CHECK_THROWS_WITH_AS(nsp::optimal_tour(g, t), doctest::Contains("room C cannot be reached"),
                         nsp::no_tour);
  }
  SUBCASE("there is no way back") {
    const auto t = nsp::Task::tour("A", nsp::Visit::at_least_once)
                       .avoid_move("B", "A")
                       .avoid_move("D", "A");
    CHECK_THROWS_WITH_AS(nsp::optimal_tour(g, t), doctest::Contains("no way back to A"),
                         nsp::no_tour);
  }
  SUBCASE("the house has no Hamiltonian cycle although every room is reachable") {
    nsp::Graph bow{"A", "B", "C", "D", "E"};  // two triangles sharing C
    bow.add_door("A", "B").add_door("B", "C").add_door("C", "A");
    bow.add_door("C", "D").add_door("D", "E").add_door("E", "C");
    CHECK_THROWS_WITH_AS(nsp::optimal_tour(bow, nsp::Task::tour("A")),
                         doctest::Contains("no Hamiltonian cycle"), nsp::no_tour);
    CHECK(*nsp::optimal_tour(bow, nsp::Task::tour("A", nsp::Visit::at_least_once)).cost == 6);
  }
  SUBCASE("directed moves leave only one direction around the ring, which is forbidden too") {
    const auto t = nsp::Task::tour("A").avoid_move("A", "B").avoid_move("A", "D");
    CHECK_THROWS_AS(nsp::optimal_tour(g, t), nsp::no_tour);
    CHECK(nsp::optimal_tour(g, nsp::Task::tour("A").avoid_move("A", "B")).rooms ==
          std::vector<std::string>{"A", "D", "C", "B", "A"});
  }
}

TEST_CASE("malformed tour tasks throw invalid_task or unknown_room") {
  nsp::Graph g{"Room1", "Room2", "Room3"};
  g.add_door("Room1", "Room2").add_door("Room2", "Room3").add_door("Room3", "Room1");
  CHECK_THROWS_AS(nsp::optimal_tour(g, nsp::Task::tour("")), nsp::invalid_task);
  nsp::Task other_goal = nsp::Task::tour("Room1");
  other_goal.goal = "Room2";
  CHECK_THROWS_WITH_AS(nsp::optimal_tour(g, other_goal), doctest::Contains("ends where it starts"),
                       nsp::invalid_task);
  CHECK_THROWS_WITH_AS(nsp::optimal_tour(g, nsp::Task::tour("Room 1")),
                       doctest::Contains("did you mean 'Room1'"), nsp::unknown_room);
  CHECK_THROWS_AS(nsp::optimal_tour(g, nsp::Task::tour("Room1").avoid_room("Room9")),
                  nsp::unknown_room);
  CHECK_THROWS_AS(nsp::heuristic_tour(g, nsp::Task::tour("Room1").avoid_move("Room1", "Kitchen")),
                  nsp::unknown_room);
}

TEST_CASE("solve() dispatches tour tasks to the exact tour") {
  nsp::Graph g{"A", "B", "C", "D"};
  g.add_door("A", "B", 1).add_door("B", "C", 1).add_door("C", "D", 1).add_door("D", "A", 1);
  g.add_door("A", "C", 5);
  const nsp::Path p = nsp::solve(g, nsp::Task::tour("A"));
  CHECK(*p.cost == 4);
  CHECK(p.size() == 5);
}

TEST_CASE("beyond exact_room_limit tour() returns a valid tour within its time budget") {
  std::mt19937 rng(31);
  for (int round = 0; round < 4; ++round) {
    const std::size_t n = 40 + 10 * round;
    auto h = random_house(rng, n, 0.3, false);
    // Lay a Hamiltonian cycle so exactly_once has an answer for the heuristic to find.
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = h.names[i];
      const auto& b = h.names[(i + 1) % n];
      if (!h.graph.has_door(a, b)) h.graph.add_door(a, b, 7);
    }
    for (auto visit : {nsp::Visit::exactly_once, nsp::Visit::at_least_once}) {
      const auto t = nsp::Task::tour("Room1", visit).avoid_move("Room2", "Room3");
      nsp::TourOptions options;
      options.time_budget = std::chrono::milliseconds{150};
      const auto begin = std::chrono::steady_clock::now();
      const nsp::Path p = nsp::tour(h.graph, t, options);
      const auto took = std::chrono::steady_clock::now() - begin;
      CAPTURE(n);
      CHECK(nsp::check_path(h.graph, t, p).empty());
      // Generous slack: the budget bounds the search, not the closure or the machine's load.
      CHECK(took < std::chrono::seconds{3});
    }
  }
}

// A budget must buy improvement over the constructed tour in large houses: trying nearest
// neighbour from every start is O(n^3) and once took the whole budget at 1000 rooms, so 2-opt
// never ran and the answer was plain nearest neighbour.
TEST_CASE("heuristic tours: on 1000 rooms a 300 ms budget improves on the construction") {
  std::mt19937 rng(11);
  auto h = random_house(rng, 1000, 0.01, false);
  const nsp::Task task = nsp::Task::tour("Room1", nsp::Visit::at_least_once);
  const nsp::Path quick = nsp::heuristic_tour(h.graph, task, std::chrono::milliseconds(0));
  const nsp::Path improved = nsp::heuristic_tour(h.graph, task, std::chrono::milliseconds(300));
  CHECK(nsp::check_path(h.graph, task, quick).empty());
  CHECK(nsp::check_path(h.graph, task, improved).empty());
  CHECK(nsp::path_cost(h.graph, improved) < nsp::path_cost(h.graph, quick) * 0.97);
}
