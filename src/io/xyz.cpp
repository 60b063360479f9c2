#include "io/xyz.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/text_file.hpp"
#include "scene/limits.hpp"

namespace mg::io {
namespace {
constexpr const char* kProperties =
    "id:I:1:type:S:1:pos:R:3:orientation:R:4:radius:R:1:shape:S:1:mu:R:1:cluster:I:1:degree:I:1:"
    "velo:R:3:omega:R:1:angle:R:1";
// Added when a state holds a polygon that is not regular (shape polygon<n>): its body-frame
// vertices, x then y, padded with 0 to Box2D's 8 (OVITO and ASE read them as 8-wide arrays).
constexpr const char* kVertexProperties = ":vertex_x:R:8:vertex_y:R:8";

// One entry of Properties=name:type:count:...; `first` is its first word on a grain line.
struct Column {
  std::string name;
  char type = 'R';
  int count = 1;
  int first = 0;
};

// The columns of a Properties= value; empty, with *error set, when it is not name:type:count
// triples.
std::vector<Column> parse_properties(const std::string& value, std::string* error) {
  std::vector<std::string> f;
  std::size_t pos = 0;
  while (true) {
    const auto colon = value.find(':', pos);
    f.push_back(value.substr(pos, colon == std::string::npos ? std::string::npos : colon - pos));
    if (colon == std::string::npos) break;
    pos = colon + 1;
  }
  std::vector<Column> cols;
  int first = 0;
  if (value.empty()) {  // no key at all reads as an empty value: say which it is
    *error = "the comment line has no Properties= (extended XYZ's column list)";
    return {};
  }
  if (f.size() % 3 != 0) {
    *error = "Properties= must be name:type:count triples, got \"" + value.substr(0, 80) + "\"";
    return {};
  }
  for (std::size_t i = 0; i < f.size(); i += 3) {
    Column c;
    c.name = f[i];
    const bool type_ok = f[i + 1].size() == 1 && std::string("RISL").find(f[i + 1][0]) != std::string::npos;
    const bool count_ok = f[i + 2].size() == 1 && f[i + 2][0] >= '1' && f[i + 2][0] <= '9';
    if (c.name.empty() || !type_ok || !count_ok) {
      *error = "Properties= entry " + f[i] + ":" + f[i + 1] + ":" + f[i + 2] + " is not name:R|I|S|L:count";
      return {};
    }
    c.type = f[i + 1][0];
    c.count = f[i + 2][0] - '0';
    c.first = first;
    first += c.count;
    cols.push_back(c);
  }
  return cols;
}

// Where the columns a state is read from start on a grain line (-1: absent). The grain type
// is the `type` column (what magrains writes: ASE reads it as a plain array and OVITO maps it
// to Particle Type), or in files written before it, and in files of other programs, `species`.
struct Layout {
  int type = -1, species = -1, pos = -1, shape = -1, radius = -1, mu = -1, angle = -1, orientation = -1;
  int velo = -1, omega = -1, cluster = -1, degree = -1, vertex_x = -1, vertex_y = -1;
  int words = 0;
};

// Columns are found by name, in any order, among any others (ASE writes species and pos
// first and may add its own): required type:S:1 (or species:S:1), pos:R:3, shape:S:1, mu:R:1
// and angle:R:1 or orientation:R:4; optional velo:R:3, omega:R:1, cluster:I:1, degree:I:1.
// With both type and species present (a magrains file written back by ASE, whose species
// are then its chemical symbols), type is the grain type.
Layout layout_of(const std::vector<Column>& cols, std::string* error) {
  Layout l;
  struct Want {
    const char* name;
    char type;
    int count;
    int* at;
  };
  const Want wants[] = {
      {"type", 'S', 1, &l.type},       {"species", 'S', 1, &l.species},
      {"pos", 'R', 3, &l.pos},         {"shape", 'S', 1, &l.shape}, {"radius", 'R', 1, &l.radius},
      {"mu", 'R', 1, &l.mu},           {"angle", 'R', 1, &l.angle}, {"orientation", 'R', 4, &l.orientation},
      {"velo", 'R', 3, &l.velo},       {"omega", 'R', 1, &l.omega}, {"cluster", 'I', 1, &l.cluster},
      {"degree", 'I', 1, &l.degree},   {"vertex_x", 'R', 8, &l.vertex_x}, {"vertex_y", 'R', 8, &l.vertex_y}};
  for (const Column& c : cols) {
    l.words = c.first + c.count;
    for (const Want& w : wants) {
      if (c.name != w.name) continue;
      if (c.type != w.type || c.count != w.count) {
        *error = std::string("Properties= column ") + w.name + " must be " + w.name + ":" + w.type + ":" +
                 std::to_string(w.count) + ", got " + c.name + ":" + c.type + ":" + std::to_string(c.count);
        return {};
      }
      if (*w.at >= 0) {  // which of the two is meant cannot be told: the last one silently won
        *error = std::string("Properties= names column ") + w.name + " twice";
        return {};
      }
      *w.at = c.first;
    }
  }
  if (l.type >= 0) l.species = l.type;
  const char* missing = l.species < 0                       ? "type:S:1 (or species:S:1)"
                        : l.pos < 0                           ? "pos:R:3"
                        : l.shape < 0                         ? "shape:S:1"
                        : l.mu < 0                            ? "mu:R:1"
                        : l.angle < 0 && l.orientation < 0    ? "angle:R:1 or orientation:R:4"
                                                              : nullptr;
  if (missing)
    *error = std::string("Properties= lacks ") + missing +
             " (a magrains state needs type, pos, shape, mu and angle or orientation; docs/file-formats.md)";
  return missing ? Layout{} : l;
}

std::string g17(double v) { return number_text(v); }

// The shape column's word: 0 for a disk, the sides of a regular polygon, 100 + n for polygon<n>
// (vertices in their own columns), -1 for any other word.
int shape_sides(const std::string& word) {
  if (const int n = sides_of_shape_name(word); n >= 0) return n;
  for (int n = 3; n <= kMaxPolygonVertices; ++n)  // a polygon that is not regular: 100 + its vertex count
    if (word == "polygon" + std::to_string(n)) return 100 + n;
  return -1;
}

// Value of key=... in the comment line, or "" when absent.
std::string comment_value(const std::string& line, const std::string& key) {
  const std::string k = key + "=";
  std::size_t pos = 0;
  while ((pos = line.find(k, pos)) != std::string::npos) {
    if (pos == 0 || line[pos - 1] == ' ') break;
    pos += k.size();
  }
  if (pos == std::string::npos) return "";
  pos += k.size();
  if (pos < line.size() && line[pos] == '"') {
    auto end = line.find('"', pos + 1);
    return line.substr(pos + 1, end == std::string::npos ? std::string::npos : end - pos - 1);
  }
  return line.substr(pos, line.find(' ', pos) - pos);
}
}  // namespace

void write_xyz_frame(std::ostream& os, const State& s, const GrainLabels& labels) {
  const double R = s.arena.circumradius_d, L = 2 * R;
  os << s.grains.size() << "\n";
  bool vertex_columns = false;
  for (const Grain& g : s.grains) vertex_columns |= g.shape.is_polygon() && !g.shape.is_regular();
  os << "Lattice=\"" << g17(L) << " 0 0 0 " << g17(L) << " 0 0 0 1\" Origin=\"" << g17(-R) << " " << g17(-R)
     << " -0.5\" Properties=" << kProperties << (vertex_columns ? kVertexProperties : "")
     << " pbc=\"F F F\" Time=" << g17(s.time_s) << " step=" << s.step << " arena_sides=" << s.arena.sides
     << " arena_circumradius_d=" << g17(R) << "\n";
  for (std::size_t i = 0; i < s.grains.size(); ++i) {
    const Grain& g = s.grains[i];
    const int cluster = i < labels.cluster.size() ? labels.cluster[i] : -1;
    const int degree = i < labels.degree.size() ? labels.degree[i] : 0;
    os << i << " type" << g.type << " " << g17(g.x_d) << " " << g17(g.y_d) << " 0 0 0 "
       << g17(std::sin(g.angle_rad / 2)) << " " << g17(std::cos(g.angle_rad / 2)) << " "
       << g17(g.shape.circumradius_d()) << " " << shape_name(g.shape) << " " << g17(g.mu) << " "
       << cluster << " " << degree << " " << g17(g.vx_dps) << " " << g17(g.vy_dps) << " 0 " << g17(g.omega_radps)
       << " " << g17(g.angle_rad);
    if (vertex_columns)
      for (bool y : {false, true})
        for (int j = 0; j < kMaxPolygonVertices; ++j)
          os << " "
             << (j < g.shape.sides() && !g.shape.is_regular() ? g17(y ? g.shape.vertex_d(j).y : g.shape.vertex_d(j).x)
                                                              : "0");
    os << "\n";
  }
}

void write_xyz_file(const std::filesystem::path& path, const State& s, const GrainLabels& labels) {
  std::ostringstream os;
  write_xyz_frame(os, s, labels);
  write_file_atomically(path, os.str());
}

namespace {
// std::getline with a CRLF line end read as LF (a file saved on Windows reads as written).
bool read_line(std::istream& in, std::string& line) {
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

// Calls on_frame(state, labels) for every frame of `text`, in order.
template <class Fn>
void for_each_frame(const std::string& text, const std::string& source, Fn&& on_frame) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  auto bad = [&](const std::string& what) -> InputError {
    return InputError(source + ":" + std::to_string(line_no) + ": " + what);
  };
  bool any = false;
  std::string outside;  // the first grain beyond its arena's wall, said once the file is read
  while (read_line(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::size_t n = 0;
    try {
      std::size_t used = 0;
      const long long v = std::stoll(line, &used);
      if (v < 0 || line.find_first_not_of(" \t\r", used) != std::string::npos) throw std::invalid_argument("");
      n = static_cast<std::size_t>(v);
    } catch (const std::exception&) {
      throw bad("expected the number of grains, got \"" + excerpt(line, 40) + "\"");
    }
    if (static_cast<double>(n) > limits::kGrainCount.hi)
      throw bad(std::to_string(n) + " grains: at most " + std::to_string(static_cast<int>(limits::kGrainCount.hi)) +
                " (as scene.n_grains)");
    if (!read_line(in, line)) throw bad("missing the comment line after the grain count");
    ++line_no;
    const std::string header = line;
    std::string layout_error;
    const auto columns = parse_properties(comment_value(line, "Properties"), &layout_error);
    const Layout lay = layout_error.empty() ? layout_of(columns, &layout_error) : Layout{};
    if (!layout_error.empty()) throw bad(layout_error);
    State s;
    GrainLabels lab;
    // The header fields, each within the bound of the config key it mirrors (limits.hpp).
    auto field = [&](const char* key, const limits::Bound& b, bool integral) {
      const std::string text = comment_value(line, key);
      double v = 0;
      try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw bad(text.empty() ? std::string("comment line lacks ") + key + "="
                               : std::string(key) + "=" + excerpt(text, 40) + " is not a number");
      }
      if (!limits::within(v, b) || (integral && v != std::floor(v)))
        throw bad(std::string(key) + "=" + excerpt(text, 40) + ": " + limits::must_be(b) +
                  (integral ? " and whole" : ""));
      return v;
    };
    s.time_s = field("Time", limits::kTime_s, false);
    s.step = static_cast<long long>(field("step", limits::kStep, true));
    s.arena.sides = static_cast<int>(field("arena_sides", limits::kArenaSides, true));
    s.arena.circumradius_d = field("arena_circumradius_d", limits::kArenaCircumradius_d, false);
    for (std::size_t i = 0; i < n; ++i) {
      if (!read_line(in, line)) throw bad("file ends after " + std::to_string(i) + " of " + std::to_string(n) + " grains");
      ++line_no;
      std::istringstream ls(line);
      std::vector<std::string> col;
      for (std::string w; ls >> w;) col.push_back(w);
      if (col.size() != static_cast<std::size_t>(lay.words))
        throw bad("expected " + std::to_string(lay.words) + " columns, got " + std::to_string(col.size()));
      Grain g;
      const std::string& species = col[lay.species];
      if (species.size() == 5 && species.rfind("type", 0) == 0 && species[4] >= '1' && species[4] <= '8')
        g.type = species[4] - '0';
      else
        throw bad(std::string(lay.type >= 0 ? "type" : "species") + " must be type1 to type8, got \"" +
                  excerpt(species, 40) + "\"");
      const std::string& shape = col[lay.shape];
      const int sides = shape_sides(shape);
      if (sides < 0)
        throw bad("shape must be disk, triangle, square, pentagon, hexagon, heptagon, octagon or polygon3 to polygon8, "
                  "got \"" + excerpt(shape, 40) + "\"");
      if (sides > 100 && (lay.vertex_x < 0 || lay.vertex_y < 0))
        throw bad("shape " + shape + " needs the columns vertex_x:R:8 and vertex_y:R:8");
      auto num = [&](int c) {
        try {
          std::size_t used = 0;
          const double v = std::stod(col[c], &used);
          if (used != col[c].size() || !std::isfinite(v)) throw std::invalid_argument("");
          return v;
        } catch (const std::out_of_range&) {  // 1e-320 is finite: its fault is its size
          throw bad("column " + std::to_string(c + 1) + " is outside the range of a double (magnitude 0 or 2.2e-308 to " +
                    "1.8e308): \"" + excerpt(col[c], 40) + "\"");
        } catch (const std::exception&) {
          throw bad("column " + std::to_string(c + 1) + " is not a finite number: \"" + excerpt(col[c], 40) + "\"");
        }
      };
      // A column within the bound of the [[grains]] key it mirrors (limits.hpp).
      auto bounded = [&](int c, const limits::Bound& b, const char* what) {
        const double v = num(c);
        if (!limits::within(b.lo >= 0 ? std::abs(v) : v, b))
          throw bad("column " + std::to_string(c + 1) + " (" + what + ") " + limits::must_be(b) +
                    (b.lo >= 0 ? " in magnitude" : "") + ", got " + excerpt(col[c], 40));
        return v;
      };
      g.x_d = bounded(lay.pos, limits::kPosition_d, "x, d");
      g.y_d = bounded(lay.pos + 1, limits::kPosition_d, "y, d");
      // A centroid beyond the wall: a grain that escaped (the authors' program lets some
      // through its wall) or a file whose arena does not fit its grains. Read as given, and
      // said once per file, since it is drawn and analysed as it stands.
      if (s.arena.distance_inside_d(g.x_d, g.y_d) < 0 && outside.empty())
        outside = source + ":" + std::to_string(line_no) + ": the grain at (" + excerpt(col[lay.pos], 24) + ", " +
                  excerpt(col[lay.pos + 1], 24) + ") d lies outside the arena of its comment line (arena_sides=" +
                  std::to_string(s.arena.sides) + ", arena_circumradius_d=" +
                  comment_value(header, "arena_circumradius_d") + ")";
      g.mu = bounded(lay.mu, limits::kDipole, "mu");
      // The size: the radius column (the circumradius; the paper's grains when absent).
      if (sides > 100) {
        std::vector<geometry::Vec2> v;
        for (int j = 0; j < sides - 100; ++j)
          v.push_back({bounded(lay.vertex_x + j, limits::kPosition_d, "vertex x, d"),
                       bounded(lay.vertex_y + j, limits::kPosition_d, "vertex y, d")});
        const std::string problem = polygon_problem(v);
        if (!problem.empty()) throw bad("the vertices of " + shape + " " + problem);
        g.shape = Shape::polygon(v);
      } else {
        g.shape = sides == 0 ? Shape::disk() : Shape::regular(sides);
      }
      if (lay.radius >= 0 && sides < 100) {
        const double r = bounded(lay.radius, limits::kGrainRadius_d, "radius, d");
        if (r != g.shape.circumradius_d())
          g.shape = sides == 0 ? Shape::disk(2 * r) : Shape::regular_circumradius(sides, r);
      }
      if (lay.velo >= 0)
        g.vx_dps = bounded(lay.velo, limits::kVelocity_dps, "vx, d/s"),
        g.vy_dps = bounded(lay.velo + 1, limits::kVelocity_dps, "vy, d/s");
      if (lay.omega >= 0) g.omega_radps = bounded(lay.omega, limits::kAngularVelocity_radps, "omega, rad/s");
      // angle repeats the orientation exactly; a file with only the quaternion (0 0 sin cos
      // of half the angle about z) gives the angle to rounding.
      g.angle_rad = lay.angle >= 0 ? bounded(lay.angle, limits::kAngle_rad, "angle, rad")
                                   : 2 * std::atan2(num(lay.orientation + 2), num(lay.orientation + 3));
      auto integer = [&](int c) {  // a value outside int would make the cast undefined
        const double v = num(c);
        if (v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0)
          throw bad("column " + std::to_string(c + 1) + " is not an integer: \"" + excerpt(col[c], 40) + "\"");
        return static_cast<int>(v);
      };
      lab.cluster.push_back(lay.cluster < 0 ? -1 : integer(lay.cluster));
      lab.degree.push_back(lay.degree < 0 ? 0 : integer(lay.degree));
      s.grains.push_back(g);
    }
    on_frame(std::move(s), std::move(lab));
    any = true;
  }
  if (!any) throw InputError(source + ": holds no state (empty file)");
  if (!outside.empty()) std::fprintf(stderr, "magrains: warning: %s; read as given\n", one_line(outside).c_str());
}

// A trajectory of 5000 grains saved every step of a long run can be large; the cap only
// stops a device or a runaway file from being read without end.
constexpr std::size_t kMaxStateBytes = std::size_t{2} << 30;

std::string slurp_state_file(const std::filesystem::path& path) {
  return read_text_file(path, "state file", kMaxStateBytes);
}
}  // namespace

State read_xyz_text(const std::string& text, const std::string& source, GrainLabels* labels) {
  State last;
  GrainLabels last_labels;
  for_each_frame(text, source, [&](State s, GrainLabels lab) {
    last = std::move(s);
    last_labels = std::move(lab);
  });
  if (labels) *labels = std::move(last_labels);
  return last;
}

State read_xyz_file(const std::filesystem::path& path, GrainLabels* labels) {
  return read_xyz_text(slurp_state_file(path), path.string(), labels);
}

std::vector<State> read_xyz_frames(const std::filesystem::path& path) {
  std::vector<State> frames;
  for_each_frame(slurp_state_file(path), path.string(), [&](State s, GrainLabels) { frames.push_back(std::move(s)); });
  return frames;
}

std::size_t nearest_frame(const std::vector<State>& frames, double time_s) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < frames.size(); ++k)
    if (std::abs(frames[k].time_s - time_s) < std::abs(frames[best].time_s - time_s)) best = k;
  return best;
}

}  // namespace mg::io
