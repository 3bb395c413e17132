// nsp::Graph and the runtime's exception types.
#include "nsp/runtime/graph.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace nsp {
namespace {

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += i + 1 == names.size() ? " or " : ", ";
    out += "'" + names[i] + "'";
  }
  return out;
}

std::string unknown_room_message(const std::string& room, const std::vector<std::string>& s,
                                 const std::vector<std::string>* known) {
  std::string msg = "unknown room '" + room + "'";
  if (!s.empty()) return msg + "; did you mean " + quoted_list(s) + "?";
  if (!known) return msg;
  if (known->empty()) return msg + " (the graph has no rooms yet: add_room() before add_door())";
  constexpr std::size_t kListed = 12;
  std::string list;
  for (std::size_t i = 0; i < known->size() && i < kListed; ++i)
    list += (i ? ", '" : "'") + (*known)[i] + "'";
  if (known->size() > kListed) list += ", ... (" + std::to_string(known->size()) + " rooms)";
  return msg + "; the rooms of the graph are " + list;
}

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// Case-insensitive Levenshtein distance, ignoring spaces/underscores/hyphens at half cost so
// that "Room 3" is close to "Room3".
double name_distance(std::string_view a, std::string_view b) {
  std::vector<double> prev(b.size() + 1), cur(b.size() + 1);
  auto skippable = [](char c) { return c == ' ' || c == '_' || c == '-'; };
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<double>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<double>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const double del = skippable(a[i - 1]) ? 0.5 : 1.0;
      const double ins = skippable(b[j - 1]) ? 0.5 : 1.0;
      const double sub = lower(a[i - 1]) == lower(b[j - 1]) ? 0.0 : 1.0;
      cur[j] = std::min({prev[j] + del, cur[j - 1] + ins, prev[j - 1] + sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string format_weight(double w) {
  std::ostringstream os;
  os << w;
  return os.str();
}

}  // namespace

unknown_room::unknown_room(std::string room, std::vector<std::string> suggestions)
    : error(unknown_room_message(room, suggestions, nullptr)),
      room_(std::move(room)),
      suggestions_(std::move(suggestions)) {}

unknown_room::unknown_room(std::string room, std::vector<std::string> suggestions,
                           const std::vector<std::string>& known_rooms)
    : error(unknown_room_message(room, suggestions, &known_rooms)),
      room_(std::move(room)),
      suggestions_(std::move(suggestions)) {}

Graph::Graph() = default;
Graph::~Graph() = default;
Graph::Graph(const Graph&) = default;
Graph::Graph(Graph&&) noexcept = default;
Graph& Graph::operator=(const Graph&) = default;
Graph& Graph::operator=(Graph&&) noexcept = default;

Graph& Graph::add_rooms(std::initializer_list<std::string> names) {
  for (const auto& n : names) add_room(n);
  return *this;
}

Graph::Graph(std::initializer_list<std::string> rooms) {
  for (const auto& r : rooms) add_room(r);
}

std::size_t Graph::find_slot(std::string_view name, std::size_t hash) const {
  const std::size_t mask = slots_.size() - 1;
  const auto tag = static_cast<std::uint32_t>(hash >> 32);
  for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
    const Slot& s = slots_[i];
    if (s.vertex_plus_one == 0) return i;
    if (s.tag == tag && names_[s.vertex_plus_one - 1] == name) return i;
  }
}

std::optional<Graph::Vertex> Graph::find_vertex(std::string_view name) const {
  if (slots_.empty()) return std::nullopt;
  const Slot& s = slots_[find_slot(name, std::hash<std::string_view>{}(name))];
  if (s.vertex_plus_one == 0) return std::nullopt;
  return static_cast<Vertex>(s.vertex_plus_one - 1);
}

// A table of `size` slots (a power of two) holding every name. Only the allocation can throw,
// and then the old table is intact.
void Graph::rebuild_index(std::size_t size) {
  std::vector<Slot> fresh(size);
  slots_.swap(fresh);
  for (std::size_t v = 0; v < names_.size(); ++v) {
    const std::size_t hash = std::hash<std::string_view>{}(names_[v]);
    Slot& s = slots_[find_slot(names_[v], hash)];
    s.tag = static_cast<std::uint32_t>(hash >> 32);
    s.vertex_plus_one = static_cast<std::uint32_t>(v + 1);
  }
}

Graph& Graph::reserve(std::size_t rooms, std::size_t doors) {
  // A hint, never an error: capped (4M rooms, 16M doors), and memory it cannot get is simply
  // not reserved (the house then grows step by step as without it).
  rooms = std::min(rooms, std::size_t{1} << 22);
  doors = std::min(doors, std::size_t{1} << 24);
  try {
    names_.reserve(rooms);
    g_.m_vertices.reserve(rooms);
    g_.m_edges.reserve(doors);
    std::size_t want = 16;
    while (want < rooms * 2) want *= 2;
    if (want > slots_.size()) rebuild_index(want);
  } catch (const std::bad_alloc&) {
  } catch (const std::length_error&) {
  }
  return *this;
}

Graph& Graph::add_room(const std::string& name) {
  if (name.empty()) throw invalid_door("a room name must not be empty");
  if (names_.size() >= std::numeric_limits<std::uint32_t>::max() - 1)
    throw invalid_door("a graph holds at most " +
                       std::to_string(std::numeric_limits<std::uint32_t>::max() - 1) + " rooms");
  // Load factor <= 1/2.
  if ((names_.size() + 1) * 2 > slots_.size()) rebuild_index(slots_.empty() ? 16 : slots_.size() * 2);
  const std::size_t hash = std::hash<std::string_view>{}(name);
  Slot& s = slots_[find_slot(name, hash)];
  if (s.vertex_plus_one != 0) return *this;  // declared before
  // names_ and the BGL vertices stay the same length even when an allocation fails (a plan may
  // catch std::bad_alloc and go on).
  names_.push_back(name);
  try {
    boost::add_vertex(name, g_);
  } catch (...) {
    names_.pop_back();
    throw;
  }
  const Vertex v = names_.size() - 1;
  // Rooms have a few doors: start each room's door list with room for 4, instead of growing it
  // 1 -> 2 -> 4 (three allocations and two copies per room in a large house). Only a hint.
  try {
    g_.m_vertices[v].m_out_edges.reserve(4);
  } catch (const std::bad_alloc&) {
  }
  s.tag = static_cast<std::uint32_t>(hash >> 32);
  s.vertex_plus_one = static_cast<std::uint32_t>(v + 1);
  return *this;
}

Graph& Graph::add_rooms(const std::vector<std::string>& names) {
  for (const auto& n : names) add_room(n);
  return *this;
}

Graph& Graph::add_door(const std::string& a, const std::string& b, double weight) {
  const Vertex va = vertex(a);
  const Vertex vb = vertex(b);
  if (!std::isfinite(weight) || weight < 0)
    throw invalid_weight("door " + a + " - " + b + " has weight " + format_weight(weight) +
                         "; weights must be finite and >= 0");
  if (va == vb) throw invalid_door("a door from room '" + a + "' to itself is not allowed");
  auto [e, exists] = boost::edge(va, vb, g_);
  if (exists) {
    const double old = boost::get(boost::edge_weight, g_, e);
    if (old != weight)
      throw invalid_door("door " + a + " - " + b + " declared twice, with weights " +
                         format_weight(old) + " and " + format_weight(weight));
    return *this;
  }
  boost::add_edge(va, vb, weight, g_);
  return *this;
}

bool Graph::has_room(std::string_view name) const { return find_vertex(name).has_value(); }

bool Graph::has_door(std::string_view a, std::string_view b) const {
  const auto va = find_vertex(a), vb = find_vertex(b);
  if (!va || !vb) return false;
  return boost::edge(*va, *vb, g_).second;
}

double Graph::weight(std::string_view a, std::string_view b) const {
  const Vertex va = vertex(a), vb = vertex(b);
  auto [e, exists] = boost::edge(va, vb, g_);
  if (!exists)
    throw invalid_door("there is no door between " + std::string(a) + " and " + std::string(b));
  return boost::get(boost::edge_weight, g_, e);
}

std::vector<std::string> Graph::neighbors(std::string_view room) const {
  const Vertex v = vertex(room);
  std::vector<std::string> out;
  for (auto [it, end] = boost::out_edges(v, g_); it != end; ++it)
    out.push_back(names_[boost::target(*it, g_)]);
  return out;
}

std::vector<std::string> Graph::rooms() const { return names_; }

std::vector<Door> Graph::doors() const {
  std::vector<Door> out;
  out.reserve(boost::num_edges(g_));
  for (auto [it, end] = boost::edges(g_); it != end; ++it)
    out.push_back({names_[boost::source(*it, g_)], names_[boost::target(*it, g_)],
                   boost::get(boost::edge_weight, g_, *it)});
  return out;
}

std::size_t Graph::door_count() const { return boost::num_edges(g_); }

bool Graph::unweighted() const {
  for (auto [it, end] = boost::edges(g_); it != end; ++it)
    if (boost::get(boost::edge_weight, g_, *it) != 1.0) return false;
  return true;
}

Graph::Vertex Graph::vertex(std::string_view name) const {
  if (auto v = find_vertex(name)) return *v;
  throw unknown_room(std::string(name), closest_rooms(name), names_);
}

std::vector<std::string> Graph::closest_rooms(std::string_view name, std::size_t limit) const {
  std::vector<std::pair<double, std::string>> scored;
  for (const auto& n : names_) scored.emplace_back(name_distance(name, n), n);
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  // Suggest only names that are plausibly a misspelling: within half the name's length.
  const double cutoff = std::max<double>(2.0, static_cast<double>(name.size()) / 2.0);
  for (const auto& [d, n] : scored) {
    if (out.size() >= limit || d > cutoff) break;
    out.push_back(n);
  }
  return out;
}

}  // namespace nsp
