// arena.*: the TV, what it shows and how bright.
#include "description/detail/key_kinds.hpp"

namespace zt::desc::detail {

void addArenaKeys(std::vector<KeySpec>& t) {
  t.push_back(pathKey(
      "arena.tv",
      "URDF of the TV the robots drive on; its `screen` link's box sets the arena's width and "
      "height, with the arena origin at the screen's bottom-left corner",
      ZT_FIELD(arena.tv)));

  t.push_back(imagePathKey(
      "arena.field",
      "PNG image shown full-screen on the TV (grey, RGB or RGBA, any size, stretched over "
      "the active area, its bottom-left pixel at the arena origin); \"\" = uniformly white",
      ZT_FIELD(arena.field)));
  t.push_back(
      imagePathKey("arena.eval",
                   "PNG goal mask for the goal metric (worlds/fields/*/eval.png): red < 128 is "
                   "goal; the same pixel "
                   "size as arena.field, stretched over the screen like it; \"\" = no goal metric",
                   ZT_FIELD(arena.eval)));
  t.push_back(numberKey("arena.gamma", "-", "Display gamma: luminance grows as (grey / 255)^gamma",
                        ZT_FIELD(arena.gamma), above(0)));
  t.push_back(numberKey(
      "arena.wall_offset", "m",
      "How far the walls stand outside the screen's active area: the strip between is the TV's "
      "unlit bezel, flush with the screen (0 = walls on the screen edge)",
      ZT_FIELD(arena.wall_offset), closed(0, 0.1)));
  t.push_back(numberKey("arena.blemish.x", "m", "Centre of a blemish in the picture, arena x",
                        ZT_FIELD(arena.blemish.x), anyValue()));
  t.push_back(numberKey("arena.blemish.y", "m", "Centre of the blemish, arena y",
                        ZT_FIELD(arena.blemish.y), anyValue()));
  t.push_back(numberKey("arena.blemish.radius", "m",
                        "Radius of a disc where the screen shows arena.blemish.grey whatever the "
                        "field says (seen by the phototransistors, not in renders); 0 = none",
                        ZT_FIELD(arena.blemish.radius), closed(0, 0.5)));
  t.push_back(numberKey("arena.blemish.grey", "-", "Grey level 0..255 shown inside the blemish",
                        ZT_FIELD(arena.blemish.grey), closed(0, 255)));
  t.push_back(numberKey("arena.peak_luminance", "cd/m^2", "Screen luminance of a full-white pixel",
                        ZT_FIELD(arena.peak_luminance), above(0)));
  t.push_back(
      numberKey("arena.black_luminance", "cd/m^2",
                "Screen luminance of a black pixel (backlight leakage); below arena.peak_luminance",
                ZT_FIELD(arena.black_luminance), atLeast(0)));
}

}  // namespace zt::desc::detail
