#pragma once
// The checks of a picture's output path and size, made before any work is done, with the
// messages of the command line's flags (--out, --size, --msaa); the Python module makes the
// same checks with the same messages.

#include <filesystem>
#include <string>
#include <utility>

namespace mg::render {

// Throws InputError (exit 2) unless the name of `out` ends in `extension` (".png", ".mp4";
// any case): the only format written to it.
void check_output_extension(const std::filesystem::path& out, const std::string& extension,
                            const std::string& option = "--out");

// Throws InputError (exit 2) unless `out` can be created: its folder exists and is a
// writable folder, `out` itself is not a folder, and check_output_extension passes.
void check_output_path(const std::filesystem::path& out, const std::string& extension,
                       const std::string& option = "--out");

// check_output_path for a picture: the name ends in .png, .svg or .pdf (picture_file.hpp).
void check_picture_output(const std::filesystem::path& out, const std::string& option = "--out");

// "WxH" -> (W, H), each 16..16384; InputError otherwise.
std::pair<int, int> parse_size(const std::string& text);

// The canvas of a picture printed `width_cm` wide at `dpi` (pixels per inch), `aspect`
// (height / width) times as high; InputError "--width <width_text>: ..." when a side would
// leave parse_size's 16..16384.
std::pair<int, int> print_canvas_size(const std::string& width_text, double width_cm, double dpi, double aspect);

// The resolution of a canvas `width_px` wide printed `width_cm` wide (--size with --width);
// InputError "--size <size_text>: ..." under 72 dpi, where 7-pt text is under 7 pixels.
double print_resolution(const std::string& size_text, int width_px, const std::string& width_text, double width_cm);

// Samples per pixel: 1, 2, 4, 8 or 16; InputError otherwise.
void check_msaa(int msaa);

}  // namespace mg::render
