#pragma once
// Extended XYZ states that OVITO opens and ASE reads as they are (docs/file-formats.md).
//
// Line 2 carries Lattice= (a box around the arena), Origin=, Properties= and the scene's
// time, step and arena. One line per grain:
//   id type pos(3, z = 0) orientation(4, quaternion about z: 0 0 sin(a/2) cos(a/2))
//   radius shape mu cluster degree velo(3) omega angle
// `angle` (rad) repeats the orientation exactly, so a state reads back bit for bit.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "scene/state.hpp"

namespace mg::io {

// Per-grain analysis columns; empty vectors write -1 and 0.
struct GrainLabels {
  std::vector<int> cluster;
  std::vector<int> degree;
};

// One frame as text.
void write_xyz_frame(std::ostream& os, const State& s, const GrainLabels& labels = {});
// A single-frame file, written atomically.
void write_xyz_file(const std::filesystem::path& path, const State& s, const GrainLabels& labels = {});

// Reads the last frame of an extended XYZ file: one written by magrains, or by another
// program (ASE, OVITO) with the columns a state needs, found by name in any order among
// others: type (type1|type2; in older files and other programs' files species), pos, shape (disk|triangle), mu, and angle or orientation;
// velo, omega, cluster and degree when present (else 0, 0, -1, 0).
// Throws InputError "<path>:<line>: <what is wrong>".
State read_xyz_file(const std::filesystem::path& path, GrainLabels* labels = nullptr);
// Same, from text; `source` names it in messages.
State read_xyz_text(const std::string& text, const std::string& source, GrainLabels* labels = nullptr);
// Every frame of a trajectory (trajectory.xyz), in file order; the same errors.
std::vector<State> read_xyz_frames(const std::filesystem::path& path);
// The index of the frame whose time is nearest `time_s` (ties: the earlier); frames non-empty.
std::size_t nearest_frame(const std::vector<State>& frames, double time_s);

}  // namespace mg::io
