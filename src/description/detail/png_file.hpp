#pragma once
// Private to description/: a PNG file (grey, RGB or RGBA, with or without palette, 8 or 16 bits)
// read through libpng into an 8-bit RGBA image, row 0 at the top as core/image.hpp.
#include <filesystem>
#include <string>

#include "core/image.hpp"

namespace zt::desc::detail {

// Throws InputError(<png path>, key, "a readable PNG image (<libpng's reason>)").
ImageRgba8 readPng(const std::filesystem::path& file, const std::string& key);

}  // namespace zt::desc::detail
