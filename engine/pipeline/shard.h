#pragma once
// Farm shards (DESIGN.md "Farm scale"): a wedge's points and a frame's tiles split among N
// processes that any scheduler runs anywhere. Shard I of N is a pure function of (I, N) and the
// work's size, so every process agrees on who renders what without talking to the others.
#include <cstddef>
#include <string>
#include <vector>

#include "render/renderer.h"

namespace glow {

struct Shard {
  int index = 0;  // 0 .. count-1
  int count = 1;
  bool operator==(const Shard&) const = default;
};

// "I/N" with 0 <= I < N (a Slurm array's SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT). `option`
// names the command-line option in the error.
Shard parseShard(const std::string& text, const std::string& option);

// Wedge points of shard I of N: every N-th point starting at I.
std::vector<size_t> shardPoints(size_t pointCount, const Shard& shard);

// Tile I of N of a width x height frame: a band of whole rows, rows [floor(I H / N),
// floor((I+1) H / N)). Throws when N exceeds the frame's height (a tile would be empty).
PixelBounds tileBounds(int width, int height, const Shard& shard);

// "X0,Y0,X1,Y1" (pbrt-v4's --pixelbounds): pixels [X0, X1) x [Y0, Y1) of a width x height frame.
PixelBounds parsePixelBounds(const std::string& text, int width, int height, const std::string& option);

}  // namespace glow
