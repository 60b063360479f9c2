// xyz_dump STATE.xyz: the last frame of a state file as the project's own reader
// (mg::io::read_xyz_file) sees it, printed as JSON, for the independent-reader tests
// (tests/formats/xyz_ase_test.py) to compare with what ASE reads.
#include <cstdio>
#include <exception>
#include <iostream>

#include <nlohmann/json.hpp>

#include "io/xyz.hpp"
#include "scene/geometry.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: xyz_dump STATE.xyz\n");
    return 2;
  }
  try {
    mg::io::GrainLabels labels;
    const mg::State s = mg::io::read_xyz_file(argv[1], &labels);
    nlohmann::json j = {{"time_s", s.time_s}, {"step", s.step}, {"arena_sides", s.arena.sides},
                        {"arena_circumradius_d", s.arena.circumradius_d}};
    for (std::size_t i = 0; i < s.grains.size(); ++i) {
      const mg::Grain& g = s.grains[i];
      j["grains"].push_back({{"type", g.type}, {"shape", std::string(mg::shape_name(g.shape))}, {"x_d", g.x_d}, {"y_d", g.y_d},
                             {"angle_rad", g.angle_rad}, {"radius_d", g.shape.circumradius_d()},
                             {"mu", g.mu}, {"vx_dps", g.vx_dps}, {"vy_dps", g.vy_dps}, {"omega_radps", g.omega_radps},
                             {"cluster", labels.cluster[i]}, {"degree", labels.degree[i]}});
    }
    std::cout << j.dump() << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "xyz_dump: %s\n", e.what());
    return 2;
  }
}
