// nsp::Graph: building houses, lookups, and the errors a model learns from.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN  // the one main of runtime_test
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "nsp/runtime.hpp"

TEST_CASE("an unknown room names the closest known room: 'Room 3' suggests 'Room3'") {
  nsp::Graph g{"Room1", "Room2", "Room3", "Kitchen"};
  try {
    g.vertex("Room 3");
    FAIL("expected unknown_room");
  } catch (const nsp::unknown_room& e) {
    CHECK(e.room() == "Room 3");
    REQUIRE_FALSE(e.suggestions().empty());
    CHECK(e.suggestions().front() == "Room3");
    CHECK(std::string(e.what()).find("unknown room 'Room 3'; did you mean 'Room3'") == 0);
  }
  CHECK_THROWS_WITH_AS(g.add_door("kitchen ", "Room1"), doctest::Contains("did you mean 'Kitchen'"),
                       nsp::unknown_room);
}

TEST_CASE("an unknown room with no similar name lists the rooms instead of guessing") {
  nsp::Graph g{"Room1", "Room2"};
  CHECK_THROWS_WITH_AS(g.vertex("Observatory"), doctest::Contains("'Room1', 'Room2'"),
                       nsp::unknown_room);
  nsp::Graph empty;
  CHECK_THROWS_WITH_AS(empty.vertex("Room1"), doctest::Contains("add_room"), nsp::unknown_room);
}

TEST_CASE("negative, NaN and infinite weights throw invalid_weight") {
  nsp::Graph g{"A", "B"};
  CHECK_THROWS_WITH_AS(g.add_door("A", "B", -1), doctest::Contains("weight -1"), nsp::invalid_weight);
  CHECK_THROWS_AS(g.add_door("A", "B", std::nan("")), nsp::invalid_weight);
  CHECK_THROWS_AS(g.add_door("A", "B", std::numeric_limits<double>::infinity()),
                  nsp::invalid_weight);
  CHECK(g.door_count() == 0);
  g.add_door("A", "B", 0);  // a zero-length door is allowed
  CHECK(g.weight("A", "B") == 0);
}

TEST_CASE("a door from a room to itself throws invalid_door") {
  nsp::Graph g{"A"};
  CHECK_THROWS_WITH_AS(g.add_door("A", "A"), doctest::Contains("to itself"), nsp::invalid_door);
}

TEST_CASE("the same door twice is harmless with the same weight and invalid_door with another") {
  nsp::Graph g{"A", "B"};
  g.add_door("A", "B", 2.5);
  g.add_door("B", "A", 2.5);
  CHECK(g.door_count() == 1);
  CHECK_THROWS_WITH_AS(g.add_door("B", "A", 3), doctest::Contains("declared twice"),
                       nsp::invalid_door);
  CHECK(g.weight("A", "B") == 2.5);
}

TEST_CASE("rooms and doors keep declaration order and doors are undirected") {
  nsp::Graph g;
  g.add_rooms({"Hall", "Kitchen", "Living Room"}).add_room("Hall");
  CHECK(g.room_count() == 3);
  CHECK(g.rooms() == std::vector<std::string>{"Hall", "Kitchen", "Living Room"});
  g.add_door("Hall", "Living Room", 3).add_door("Kitchen", "Hall");
  CHECK(g.has_door("Living Room", "Hall"));
  CHECK_FALSE(g.has_door("Kitchen", "Living Room"));
  CHECK_FALSE(g.has_door("Kitchen", "Nowhere"));
  CHECK(g.neighbors("Hall") == std::vector<std::string>{"Living Room", "Kitchen"});
  CHECK(g.weight("Living Room", "Hall") == 3);
  CHECK_THROWS_AS(g.weight("Kitchen", "Living Room"), nsp::invalid_door);
  const auto doors = g.doors();
  REQUIRE(doors.size() == 2);
  CHECK(doors[0].a == "Hall");
  CHECK(doors[0].b == "Living Room");
  CHECK_FALSE(g.unweighted());
  CHECK(g.name(g.vertex("Kitchen")) == "Kitchen");
  CHECK(boost::num_vertices(g.bgl()) == 3);
}

TEST_CASE("a house described without distances is unweighted") {
  nsp::Graph g{"A", "B", "C"};
  g.add_door("A", "B").add_door("B", "C");
  CHECK(g.unweighted());
}

TEST_CASE("an empty room name is refused") {
  nsp::Graph g;
  CHECK_THROWS_AS(g.add_room(""), nsp::error);
}

// The name index is our own open-addressing table: check it against std::map on a large house,
// with and without reserve(), names that share long prefixes, copies and moves.
TEST_CASE("the room index finds every room of a large house, with and without reserve()") {
  for (bool reserve : {false, true}) {
    CAPTURE(reserve);
    nsp::Graph g;
    constexpr int kRooms = 20000;
    if (reserve) g.reserve(kRooms, 2 * kRooms);
    std::map<std::string, std::size_t> expected;
    for (int i = 0; i < kRooms; ++i) {
      const std::string name = (i % 3 ? "Room" : "A much longer room name shared by many #") +
                               std::to_string(i * 7919 % 100003);
      const bool fresh = expected.emplace(name, expected.size()).second;
      g.add_room(name);
      if (!fresh) CHECK(g.room_count() == expected.size());
      g.add_room(name);  // declaring it again does nothing
    }
    REQUIRE(g.room_count() == expected.size());
    for (const auto& [name, order] : expected) {
      REQUIRE(g.has_room(name));
      CHECK(g.vertex(name) == order);
      CHECK(g.name(g.vertex(name)) == name);
      CHECK_FALSE(g.has_room(name + "x"));
    }
    CHECK_FALSE(g.has_room(""));
    CHECK_THROWS_AS(g.vertex("Room100004"), nsp::unknown_room);
    for (int i = 0; i + 1 < kRooms; i += 2) g.add_door(g.rooms()[0], g.rooms()[i + 1], 1.0 + i % 5);
    nsp::Graph copy = g;
    nsp::Graph moved = std::move(copy);
    for (const auto& [name, order] : expected) REQUIRE(moved.vertex(name) == order);
    CHECK(moved.door_count() == g.door_count());
  }
}

TEST_CASE("reserve() is only a hint: before, after and beyond the rooms there are") {
  nsp::Graph g;
  g.add_rooms({"A", "B"});
  g.reserve(1);  // fewer than there are
  g.reserve(1000, 10);
  g.add_room("C").add_door("A", "C", 2.0);
  CHECK(g.rooms() == std::vector<std::string>{"A", "B", "C"});
  CHECK(g.vertex("B") == 1);
  CHECK(g.weight("C", "A") == 2.0);
  g.reserve(std::size_t{1} << 62, std::size_t{1} << 62);  // absurd hint: capped, not an abort
  CHECK(g.has_door("A", "C"));
}
