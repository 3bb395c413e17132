// Problem -> the C++ plan an LLM should write: the three entry points of contracts.md, the
// house built from constant tables of rooms and doors (add_room/add_door in two loops: a call
// per door made the compile grow with the house), the task with the Task builders, nsp::solve.
#include <sstream>
#include <string>

#include "offline_model.hpp"
#include "sentences.hpp"

namespace nsp::offline {
namespace {

// A C++ string literal that means exactly `s`. Room names come from untrusted text, so every
// byte outside printable ASCII becomes a fixed-width octal escape (no hex: \x is greedy), and
// '?' is escaped so no "??=" trigraph can form under any -std.
std::string cpp_literal(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '"': out += "\\\""; break;
      case '?': out += "\\?"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c >= 0x7f) {
          const char oct[] = {'\\', static_cast<char>('0' + (c >> 6)),
                              static_cast<char>('0' + ((c >> 3) & 7)),
                              static_cast<char>('0' + (c & 7)), 0};
          out += oct;
        } else {
          out.push_back(static_cast<char>(c));
        }
    }
  }
  return out + "\"";
}

std::string cpp_number(double v) {
  std::string s = detail::format_number(v);
  if (s.find('.') == std::string::npos) s += ".0";
  return s;
}

const char* solve_comment(const Task& t) {
  switch (t.kind) {
    case TaskKind::shortest_path:
      return "  // Dijkstra on the house with the avoided rooms and moves taken out; throws\n"
             "  // nsp::no_path when the goal cannot be reached under the constraints.\n";
    case TaskKind::tour:
      return t.visit == Visit::exactly_once
                 ? "  // The cheapest Hamiltonian cycle from the start (exact for small houses); throws\n"
                   "  // nsp::no_tour when the house has none.\n"
                 : "  // The cheapest closed walk through every room (rooms may be passed again); throws\n"
                   "  // nsp::no_tour when some room cannot be reached and left.\n";
    case TaskKind::visit_in_order:
      return "  // Cheapest legs start -> each waypoint in order -> goal, under the constraints.\n";
    case TaskKind::custom: break;
  }
  return "";
}

}  // namespace

std::string emit_cpp(const Problem& p) {
  std::ostringstream o;
  o << "// Plan written by the nsp-jit offline model.\n"
    << "#include \"nsp/runtime.hpp\"\n\n"
    << "// The house: " << p.rooms.size() << " rooms, " << p.doors.size() << " doors"
    << (p.weighted ? "" : " (no distances given: every door weighs 1)") << ".\n"
    << "nsp::Graph create_graph() {\n"
    << "  // The house as data and one loop per table: a call per door would compile slower.\n"
    << "  static constexpr const char* kRooms[] = {";
  for (std::size_t i = 0; i < p.rooms.size(); ++i) {
    if (i) o << (i % 6 == 0 ? ",\n                                           " : ", ");
    o << cpp_literal(p.rooms[i]);
  }
  o << "};\n";
  if (!p.doors.empty()) {  // (an empty array would not compile)
    o << "  struct DoorRow {\n    const char* a;\n    const char* b;\n    double weight = 1;\n  };\n"
      << "  static constexpr DoorRow kDoors[] = {\n";
    for (const auto& d : p.doors) {
      o << "      {" << cpp_literal(d.a) << ", " << cpp_literal(d.b);
      if (p.weighted) o << ", " << cpp_number(d.weight);
      o << "},\n";
    }
    o << "  };\n";
  }
  o << "  nsp::Graph graph;\n"
    << "  for (const char* room : kRooms) graph.add_room(room);\n";
  if (!p.doors.empty()) o << "  for (const DoorRow& d : kDoors) graph.add_door(d.a, d.b, d.weight);\n";
  o << "  return graph;\n}\n\n";

  const Task& t = p.task;
  o << "nsp::Task make_task() {\n  nsp::Task task = ";
  switch (t.kind) {
    case TaskKind::shortest_path:
      o << "nsp::Task::shortest_path(" << cpp_literal(t.start) << ", " << cpp_literal(t.goal) << ")";
      break;
    case TaskKind::tour:
      o << "nsp::Task::tour(" << cpp_literal(t.start) << ", nsp::Visit::" << to_string(t.visit) << ")";
      break;
    case TaskKind::visit_in_order: {
      o << "nsp::Task::visit_in_order(" << cpp_literal(t.start) << ", {";
      for (std::size_t i = 0; i < t.visit_rooms.size(); ++i)
        o << (i ? ", " : "") << cpp_literal(t.visit_rooms[i]);
      o << "}, " << cpp_literal(t.goal) << ")";
      break;
    }
    case TaskKind::custom:
      o << "nsp::Task::custom(" << cpp_literal(t.start) << ", " << cpp_literal(t.goal) << ")";
      break;
  }
  o << ";\n";
  for (const auto& r : t.avoid_rooms) o << "  task.avoid_room(" << cpp_literal(r) << ");\n";
  for (const auto& m : t.avoid_moves)
    o << "  task.avoid_move(" << cpp_literal(m.from) << ", " << cpp_literal(m.to) << ");\n";
  o << "  return task;\n}\n\n";

  o << "nsp::Path solve_problem(const nsp::Graph& graph, const nsp::Task& task) {\n"
    << solve_comment(t) << "  return nsp::solve(graph, task);\n}\n";
  return o.str();
}

}  // namespace nsp::offline
