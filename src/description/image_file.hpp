#pragma once
// PNG files in and out (libpng stays inside description/). Images are core/image.hpp RGBA, row 0
// at the top. Every folder that reads or writes a PNG (fields, renders, plots' inputs) calls these.
#include <filesystem>
#include <string>

#include "core/image.hpp"

namespace zt::desc {

// Throws InputError(<png path>, key, "a readable PNG image (<libpng's reason>)"). `key` names the
// world key or flag the path came from, for the message.
ImageRgba8 readPngFile(const std::filesystem::path& file, const std::string& key);

// Writes an 8-bit RGBA PNG (RGB when every alpha is 255, to keep files small) to `file + ".part"`
// and renames it, so a killed writer never leaves a complete-looking file. Throws
// std::runtime_error naming the file when it cannot be written.
void writePngFile(const std::filesystem::path& file, const ImageRgba8& image);

// Grey 8-bit PNG from the red channel (fields, masks); same atomic write.
void writeGreyPngFile(const std::filesystem::path& file, const ImageRgba8& image);

}  // namespace zt::desc
