#pragma once
// A record of the ray queries one thread makes: surface closest-hit and any-hit rays through
// EmbreeScene and the glow's bound queries through GlowAccel, in the order they were made. The
// renderer benchmark (bench/render_bench.cpp) records one pass of the path tracer and traces the
// same queries again with nothing else around them, which splits a path's cost into its rays
// and its shading (docs/renderer.md, Benchmarks). Off unless a log is set: one thread-local
// pointer test per query.
#include <vector>

#include "render/ray.h"

namespace glow {

enum class RayQuery {
  SurfaceClosestHit,  // EmbreeScene::intersect
  SurfaceAnyHit,      // EmbreeScene::occluded
  GlowCrossings,      // GlowAccel::crossings, the query's tMax in ray.tMax
};

struct LoggedQuery {
  RayQuery kind = RayQuery::SurfaceClosestHit;
  Ray ray;
};

// While `log` is set, every query the calling thread makes is appended to it; nullptr stops.
void logRayQueriesOfThisThread(std::vector<LoggedQuery>* log);

// Called by the query functions themselves.
void recordRayQuery(RayQuery kind, const Ray& ray);

}  // namespace glow
