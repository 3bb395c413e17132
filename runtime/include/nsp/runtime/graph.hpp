// nsp::Graph: an undirected house of named rooms joined by weighted doors, on Boost.Graph.
#pragma once
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>  // not needed here any more; kept: plans may rely on it
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include "nsp/runtime/errors.hpp"

namespace nsp {

// One door between two rooms; doors are undirected.
struct Door {
  std::string a;
  std::string b;
  double weight = 1.0;
};

class Graph {
 public:
  // The Boost.Graph type underneath, for plans that want BGL algorithms directly.
  // Vertex property: room name; edge property: weight. Doors are never removed, so the edge
  // list is a vector (one growing block) rather than BGL's default list (a node per door).
  using Bgl = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                    boost::property<boost::vertex_name_t, std::string>,
                                    boost::property<boost::edge_weight_t, double>,
                                    boost::no_property, boost::vecS>;
  using Vertex = Bgl::vertex_descriptor;
  using Edge = Bgl::edge_descriptor;

  // Special members live in the runtime library, not inline: otherwise every plan would
  // instantiate and code-generate Boost's adjacency_list copies and destructors (most of a
  // warm compile's time).
  Graph();
  ~Graph();
  Graph(const Graph&);
  Graph(Graph&&) noexcept;
  Graph& operator=(const Graph&);
  Graph& operator=(Graph&&) noexcept;
  Graph(std::initializer_list<std::string> rooms);

  // Makes room for `rooms` rooms and `doors` doors in all, so that building a large house does
  // not grow (and copy) its tables step by step. Only a hint: adding more is fine.
  Graph& reserve(std::size_t rooms, std::size_t doors = 0);
  // Declares a room; declaring an existing room again does nothing.
  Graph& add_room(const std::string& name);
  Graph& add_rooms(const std::vector<std::string>& names);
  Graph& add_rooms(std::initializer_list<std::string> names);  // add_rooms({"A", "B"})
  // Adds an undirected door. Both rooms must be declared (unknown_room otherwise, with the
  // closest known names). Weight must be finite and >= 0 (invalid_weight); a door to the room
  // itself, or a second declaration with another weight, throws invalid_door; the same door
  // with the same weight again does nothing.
  Graph& add_door(const std::string& a, const std::string& b, double weight = 1.0);

  bool has_room(std::string_view name) const;
  bool has_door(std::string_view a, std::string_view b) const;
  // Weight of the door a-b; throws unknown_room or invalid_door (no such door).
  double weight(std::string_view a, std::string_view b) const;
  // Neighbouring rooms of a room, in the order their doors were added.
  std::vector<std::string> neighbors(std::string_view room) const;
  // All rooms in declaration order, and all doors in insertion order.
  std::vector<std::string> rooms() const;
  std::vector<Door> doors() const;
  std::size_t room_count() const { return names_.size(); }
  std::size_t door_count() const;
  // True when every door weight is 1 (the house was described without distances).
  bool unweighted() const;

  // Name <-> vertex. vertex() throws unknown_room (with suggestions) for an unknown name.
  Vertex vertex(std::string_view name) const;
  const std::string& name(Vertex v) const { return names_.at(v); }
  const Bgl& bgl() const { return g_; }

  // Up to `limit` declared names closest to `name` (case-insensitive edit distance), best first.
  std::vector<std::string> closest_rooms(std::string_view name, std::size_t limit = 3) const;

 private:
  // Name -> vertex: open addressing with linear probing over a power-of-two table, looked up
  // by string_view (no std::string is built per lookup). A slot holds the vertex number + 1
  // (0: empty) and 32 bits of the name's hash, so most mismatches never touch the name.
  struct Slot {
    std::uint32_t tag = 0;
    std::uint32_t vertex_plus_one = 0;
  };
  // The slot holding `name`, or the empty slot where it would be inserted.
  std::size_t find_slot(std::string_view name, std::size_t hash) const;
  std::optional<Vertex> find_vertex(std::string_view name) const;
  void rebuild_index(std::size_t size);

  Bgl g_;
  std::vector<std::string> names_;
  std::vector<Slot> slots_;
};

}  // namespace nsp
