#include "core/text_file.hpp"

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace mg {

std::string read_text_file(const std::filesystem::path& path, std::string_view what, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string name = path.string(), kind(what);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(name + ": cannot open " + kind);
  // A folder opens as an empty stream on Linux, which would read as an empty file.
  if (fs::is_directory(st)) throw InputError(name + ": is a folder, not a " + kind);
  if (!fs::is_regular_file(st)) throw InputError(name + ": not a regular file (a " + kind + " must be one)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(name + ": cannot read " + kind);
  if (size > max_bytes)
    throw InputError(name + ": larger than " + std::to_string(max_bytes >> 20) + " MiB, too large for a " + kind);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open " + kind);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != size) throw InputError(name + ": cannot read " + kind);
  return text;
}

std::optional<std::string> read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return ss.str();
}

}  // namespace mg
