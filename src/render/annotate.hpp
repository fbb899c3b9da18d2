#pragma once
// Drawing on rendered frames for people: Pixy block boxes with their signature numbers, in the
// colour each signature stands for.
#include <vector>

#include "core/image.hpp"
#include "vision/ccc.hpp"
#include "vision/signature.hpp"

namespace zt::render {

// A fully saturated display colour whose Pixy chroma is the centre of the signature's taught
// box: (R - G) / (R + G + B) = u and (B - G) / (R + G + B) = v, scaled so the largest channel is
// 255. Falls back to white for a box centred on grey.
Rgba8 signatureColour(const vision::Signature& sig);

// Draws each block's inclusive box (left = x - width / 2, right = left + width; likewise
// vertically, as vision::Block defines them) one pixel wide and its signature number (a 3 x 5
// pixel digit) just above the box's top-left corner, in its signature's colour (white for a
// signature not in `signatures`). Pixels outside the image are skipped.
void drawBlocks(ImageRgba8& img, const std::vector<vision::Block>& blocks,
                const std::vector<vision::Signature>& signatures);

}  // namespace zt::render
