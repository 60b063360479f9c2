// libFuzzer target: the XYZ state reader, mg::io::read_xyz_text.
//
// Criterion: accepted or InputError (one line); an accepted state round-trips exactly:
// write_xyz_frame(read(write_xyz_frame(s))) gives the same text as write_xyz_frame(s).

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "io/xyz.hpp"

namespace {
std::string frame_text(const mg::State& s, const mg::io::GrainLabels& labels) {
  std::ostringstream os;
  mg::io::write_xyz_frame(os, s, labels);
  return os.str();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  mg::State s;
  mg::io::GrainLabels labels;
  try {
    s = mg::io::read_xyz_text(input, "fuzz.xyz", &labels);
  } catch (const mg::InputError& e) {
    mg::fuzz::check_one_line(e);
    return 0;
  }
  if (labels.cluster.size() != s.grains.size() || labels.degree.size() != s.grains.size())
    mg::fuzz::finding("labels do not match the grain count");
  (void)mg::kinetic_energy_J(s);
  const std::string once = frame_text(s, labels);
  mg::io::GrainLabels labels2;
  std::string twice;
  try {
    twice = frame_text(mg::io::read_xyz_text(once, "roundtrip.xyz", &labels2), labels2);
  } catch (const mg::InputError& e) {
    mg::fuzz::finding(std::string("write_xyz_frame output of an accepted state is refused: ") + e.what());
  }
  if (twice != once) mg::fuzz::finding("XYZ state does not round-trip:\n" + once + "\n----\n" + twice);
  return 0;
}
